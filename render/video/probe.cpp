#include "probe.hpp"

#include "libav_util.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <cairo.h>

#include <stdexcept>

namespace kneewalk::video {
namespace {

constexpr const char* kWho = "video probe";

// The first video stream of a file, opened for decoding.
class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {
    detail::quiet_libav();
    ok(avformat_open_input(&fmt_, path.c_str(), nullptr, nullptr), "opening");
    ok(avformat_find_stream_info(fmt_, nullptr), "reading stream info");
    const AVCodec* codec = nullptr;
    index_ = ok(av_find_best_stream(fmt_, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0), "finding a video stream");
    dec_ = avcodec_alloc_context3(codec);
    pkt_ = av_packet_alloc();
    frame_ = av_frame_alloc();
    if (!dec_ || !pkt_ || !frame_) throw std::runtime_error(std::string(kWho) + ": out of memory");
    ok(avcodec_parameters_to_context(dec_, stream()->codecpar), "copying codec parameters");
    dec_->thread_count = 1;
    ok(avcodec_open2(dec_, codec, nullptr), "opening the decoder");
  }
  ~Reader() {
    av_frame_free(&frame_);
    av_packet_free(&pkt_);
    avcodec_free_context(&dec_);
    avformat_close_input(&fmt_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  const AVStream* stream() const { return fmt_->streams[index_]; }
  const AVFormatContext* format() const { return fmt_; }
  const AVCodecContext* decoder() const { return dec_; }

  // Calls on_frame(const AVFrame&) for each frame in display order until it returns false.
  template <class F>
  void each_frame(F&& on_frame) {
    bool more = true;
    auto receive = [&] {
      while (more) {
        const int ret = avcodec_receive_frame(dec_, frame_);
        if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
        ok(ret, "decoding");
        more = on_frame(static_cast<const AVFrame&>(*frame_));
        av_frame_unref(frame_);
      }
    };
    while (more) {
      const int ret = av_read_frame(fmt_, pkt_);
      if (ret == AVERROR_EOF) break;
      ok(ret, "reading a packet");
      if (pkt_->stream_index == index_) {
        const int sent = avcodec_send_packet(dec_, pkt_);
        av_packet_unref(pkt_);
        ok(sent, "decoding");
        receive();
      } else {
        av_packet_unref(pkt_);
      }
    }
    if (!more) return;
    ok(avcodec_send_packet(dec_, nullptr), "flushing the decoder");
    receive();
  }

 private:
  int ok(int ret, const char* what) const { return detail::check(ret, kWho, what, path_); }

  std::string path_;
  AVFormatContext* fmt_ = nullptr;
  AVCodecContext* dec_ = nullptr;
  AVPacket* pkt_ = nullptr;
  AVFrame* frame_ = nullptr;
  int index_ = -1;
};

RgbImage to_rgb(const AVFrame& f) {
  const auto src_fmt = static_cast<AVPixelFormat>(f.format);
  // FULL_CHR_H_INT: without it the accurate-rounding path darkens every colour by ~2 levels.
  SwsContext* sws =
      sws_getContext(f.width, f.height, src_fmt, f.width, f.height, AV_PIX_FMT_RGB24,
                     SWS_BILINEAR | SWS_FULL_CHR_H_INT | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr);
  if (!sws) throw std::runtime_error(std::string(kWho) + ": cannot convert frames to RGB");
  // Undo the matrix and range the frame was tagged with (BT.601 when untagged).
  const int cs = f.colorspace == AVCOL_SPC_BT709 ? SWS_CS_ITU709 : SWS_CS_DEFAULT;
  const int* table = sws_getCoefficients(cs);
  sws_setColorspaceDetails(sws, table, f.color_range == AVCOL_RANGE_JPEG, table, 1, 0, 1 << 16, 1 << 16);
  RgbImage img;
  img.width = f.width;
  img.height = f.height;
  img.rgb.resize(std::size_t(3) * f.width * f.height);
  uint8_t* dst[1] = {img.rgb.data()};
  const int dst_stride[1] = {3 * f.width};
  sws_scale(sws, f.data, f.linesize, 0, f.height, dst, dst_stride);
  sws_freeContext(sws);
  return img;
}

}  // namespace

VideoInfo probe(const std::string& path) {
  Reader r(path);
  const AVStream* st = r.stream();
  VideoInfo info;
  info.codec = avcodec_get_name(st->codecpar->codec_id);
  const char* pix = av_get_pix_fmt_name(static_cast<AVPixelFormat>(st->codecpar->format));
  info.pixel_format = pix ? pix : "unknown";
  info.width = st->codecpar->width;
  info.height = st->codecpar->height;
  info.avg_fps = av_q2d(st->avg_frame_rate);
  if (st->duration != AV_NOPTS_VALUE)
    info.duration_s = double(st->duration) * av_q2d(st->time_base);
  else if (r.format()->duration != AV_NOPTS_VALUE)
    info.duration_s = double(r.format()->duration) / AV_TIME_BASE;
  r.each_frame([&](const AVFrame&) {
    ++info.frames;
    return true;
  });
  return info;
}

RgbImage decode_frame_rgb(const std::string& path, int index) {
  if (index < 0)
    throw std::invalid_argument(std::string(kWho) + ": frame index " + std::to_string(index) + " is negative");
  Reader r(path);
  RgbImage img;
  int n = 0;
  r.each_frame([&](const AVFrame& f) {
    if (n++ < index) return true;
    img = to_rgb(f);
    return false;
  });
  if (n <= index)
    throw std::out_of_range(std::string(kWho) + ": frame " + std::to_string(index) + " of '" + path +
                            "' requested but it has only " + std::to_string(n) + " frames");
  return img;
}

void write_png(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != std::size_t(3) * image.width * image.height)
    throw std::invalid_argument("write_png: image for '" + path + "' is empty or inconsistent");
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height);
  cairo_surface_flush(s);
  uint8_t* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<uint32_t*>(data + std::ptrdiff_t(y) * stride);
    const uint8_t* px = image.rgb.data() + std::size_t(3) * image.width * y;
    for (int x = 0; x < image.width; ++x, px += 3)
      row[x] = 0xff000000u | uint32_t(px[0]) << 16 | uint32_t(px[1]) << 8 | px[2];
  }
  cairo_surface_mark_dirty(s);
  const cairo_status_t st = cairo_surface_write_to_png(s, path.c_str());
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("write_png: cannot write '" + path + "': " + cairo_status_to_string(st));
}

}  // namespace kneewalk::video
