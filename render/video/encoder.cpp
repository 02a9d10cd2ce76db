#include "encoder.hpp"

#include "libav_util.hpp"

#include "io/atomic_file.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>

namespace kneewalk::video {
namespace {

constexpr const char* kWho = "VideoEncoder";

[[noreturn]] void bad(const std::string& msg) { throw std::invalid_argument(std::string(kWho) + ": " + msg); }

void validate(const std::string& path, int width, int height, double fps, const EncoderOptions& o) {
  auto check_size = [](const char* name, int v) {
    if (v <= 0) bad(std::string(name) + " " + std::to_string(v) + " must be positive");
    if (v % 2 != 0) bad(std::string(name) + " " + std::to_string(v) + " must be even (yuv420p halves chroma)");
    if (v > kMaxVideoSize)
      bad(std::string(name) + " " + std::to_string(v) + " exceeds the maximum " + std::to_string(kMaxVideoSize));
  };
  check_size("width", width);
  check_size("height", height);
  if (!(fps > 0.0 && fps <= kMaxVideoFps)) {  // also rejects NaN
    char msg[96];
    std::snprintf(msg, sizeof msg, "fps %g must be > 0 and <= %g", fps, kMaxVideoFps);
    bad(msg);
  }
  if (o.crf < 0 || o.crf > 51) bad("crf " + std::to_string(o.crf) + " must be in [0, 51]");
  if (o.threads < 0 || o.threads > 64)
    bad("threads " + std::to_string(o.threads) + " must be in [0, 64] (0 = automatic)");
  if (path.empty()) bad("output path is empty");
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) bad("output path '" + path + "' is a directory");
  const fs::path dir = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) bad("'" + dir.string() + "' is not a directory");
  if (!fs::is_directory(dir, ec)) bad("directory '" + dir.string() + "' does not exist");
  if (access(dir.c_str(), W_OK) != 0)
    bad("directory '" + dir.string() + "' is not writable (" + std::strerror(errno) + ")");
}

}  // namespace

struct VideoEncoder::Impl {
  std::string path, tmp, codec_name;
  std::optional<io::TempFile> file;  // the muxer writes `tmp`; removed unless finished
  int width = 0, height = 0;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* st = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* pkt = nullptr;
  SwsContext* sws = nullptr;  // set for EncoderOptions::Converter::Swscale only
  PixelOrder input = PixelOrder::RGBA;
  int64_t next_pts = 0;
  enum class State { Open, Finished, Failed } state = State::Open;

  ~Impl() { release(); }

  void release() {
    sws_freeContext(sws);
    sws = nullptr;
    av_packet_free(&pkt);
    av_frame_free(&frame);
    avcodec_free_context(&enc);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
      fmt = nullptr;
    }
  }

  int ok(int ret, const char* what) const { return detail::check(ret, kWho, what, path); }

  // Moves every packet the encoder has ready into the muxer.
  void drain() {
    for (;;) {
      const int ret = avcodec_receive_packet(enc, pkt);
      if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
      ok(ret, "encoding");
      // libx264 leaves durations unset; the last one decides the container's duration.
      if (pkt->duration == 0) pkt->duration = 1;
      av_packet_rescale_ts(pkt, enc->time_base, st->time_base);
      pkt->stream_index = st->index;
      ok(av_interleaved_write_frame(fmt, pkt), "writing a packet");
    }
  }

  // After any error: nothing more can be written, and the partial file goes.
  void fail() {
    state = State::Failed;
    release();
    file.reset();
  }

  void require_open(const char* call) const {
    if (state == State::Finished)
      throw std::logic_error(std::string(kWho) + ": " + call + " after finish() for '" + path + "'");
    if (state == State::Failed)
      throw std::logic_error(std::string(kWho) + ": " + call + " after an earlier error for '" + path + "'");
  }
};

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps, const EncoderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  validate(path, width, height, fps, options);
  detail::quiet_libav();
  Impl& m = *impl_;
  m.path = path;
  m.width = width;
  m.height = height;
  m.file.emplace(path);  // from here on it is removed unless finished
  m.tmp = m.file->path();

  // The temp name does not end in .mp4, so name the muxer explicitly.
  m.ok(avformat_alloc_output_context2(&m.fmt, nullptr, "mp4", m.tmp.c_str()), "allocating the muxer");
  m.fmt->flags |= AVFMT_FLAG_BITEXACT;  // no encoder version or creation time in the metadata

  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!codec) throw std::runtime_error(std::string(kWho) + ": no H.264 encoder in this libavcodec");
  m.codec_name = codec->name;

  m.st = avformat_new_stream(m.fmt, nullptr);
  m.enc = avcodec_alloc_context3(codec);
  m.frame = av_frame_alloc();
  m.pkt = av_packet_alloc();
  if (!m.st || !m.enc || !m.frame || !m.pkt)
    throw std::runtime_error(std::string(kWho) + ": out of memory setting up '" + path + "'");

  // Exact for integer and NTSC-style rates (29.97 -> 30000/1001).
  const AVRational rate = av_d2q(fps, 1 << 16);
  m.enc->width = width;
  m.enc->height = height;
  m.enc->pix_fmt = AV_PIX_FMT_YUV420P;
  m.enc->time_base = av_inv_q(rate);
  m.enc->framerate = rate;
  m.enc->sample_aspect_ratio = AVRational{1, 1};
  m.enc->gop_size = std::max(1, int(std::lround(2.0 * fps)));  // a keyframe every 2 s for seeking
  m.enc->thread_count = options.threads;
  m.enc->flags |= AV_CODEC_FLAG_BITEXACT;
  if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  // Tag what sws_scale produces so players convert back with the same matrix.
  m.enc->colorspace = AVCOL_SPC_BT709;
  m.enc->color_primaries = AVCOL_PRI_BT709;
  m.enc->color_trc = AVCOL_TRC_BT709;
  m.enc->color_range = AVCOL_RANGE_MPEG;

  AVDictionary* codec_opts = nullptr;  // options a fallback encoder does not know stay unused
  av_dict_set(&codec_opts, "preset", options.preset.c_str(), 0);
  if (!options.tune.empty()) av_dict_set(&codec_opts, "tune", options.tune.c_str(), 0);
  av_dict_set_int(&codec_opts, "crf", options.crf, 0);
  // x264's macroblock tree reads memory it never wrote (the bytes then depend on the process's
  // heap history); without it the output is byte-reproducible, and for these drawings a given
  // size buys the same quality (measured within 0.3 dB PSNR).
  av_dict_set(&codec_opts, "x264-params", "mbtree=0", 0);
  const int opened = avcodec_open2(m.enc, codec, &codec_opts);
  av_dict_free(&codec_opts);
  m.ok(opened, ("opening encoder " + m.codec_name + " (preset '" + options.preset + "')").c_str());

  m.ok(avcodec_parameters_from_context(m.st->codecpar, m.enc), "copying codec parameters");
  m.st->time_base = m.enc->time_base;
  m.st->avg_frame_rate = rate;
  m.st->r_frame_rate = rate;

  m.ok(avio_open(&m.fmt->pb, m.tmp.c_str(), AVIO_FLAG_WRITE), "opening the output");
  AVDictionary* mux_opts = nullptr;
  av_dict_set(&mux_opts, "movflags", "+faststart", 0);  // moov first: browsers start at once
  const int header = avformat_write_header(m.fmt, &mux_opts);
  av_dict_free(&mux_opts);
  m.ok(header, "writing the MP4 header");

  m.frame->format = m.enc->pix_fmt;
  m.frame->width = width;
  m.frame->height = height;
  m.ok(av_frame_get_buffer(m.frame, 0), "allocating a frame");

  m.input = options.input;
  if (options.converter == EncoderOptions::Converter::Swscale) {
    const AVPixelFormat in = options.input == PixelOrder::RGBA ? AV_PIX_FMT_RGBA : AV_PIX_FMT_BGRA;
    // BITEXACT: the same pixels give the same YUV on every CPU, whatever SIMD it has.
    m.sws = sws_getContext(width, height, in, width, height, AV_PIX_FMT_YUV420P,
                           SWS_BILINEAR | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr);
    if (!m.sws) throw std::runtime_error(std::string(kWho) + ": cannot create the RGB->YUV converter");
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(m.sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  }
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::push_frame(const std::uint8_t* pixels, std::ptrdiff_t stride) {
  Impl& m = *impl_;
  m.require_open("push_frame");
  if (!pixels) throw std::invalid_argument(std::string(kWho) + ": push_frame got a null pixel pointer");
  if (stride < std::ptrdiff_t(4) * m.width || stride > std::numeric_limits<int>::max())
    throw std::invalid_argument(std::string(kWho) + ": stride " + std::to_string(stride) +
                                " is not in [4 * width = " + std::to_string(4 * m.width) + ", 2^31)");
  try {
    // The encoder may still reference the previous frame's buffers.
    m.ok(av_frame_make_writable(m.frame), "making the frame writable");
    if (m.sws) {
      const int src_stride = int(stride);
      sws_scale(m.sws, &pixels, &src_stride, 0, m.height, m.frame->data, m.frame->linesize);
    } else {
      to_yuv420(pixels, stride, m.width, m.height, m.input,
                {m.frame->data[0], m.frame->data[1], m.frame->data[2], m.frame->linesize[0], m.frame->linesize[1],
                 m.frame->linesize[2]});
    }
    m.frame->pts = m.next_pts++;
    m.ok(avcodec_send_frame(m.enc, m.frame), "sending a frame");
    m.drain();
  } catch (...) {
    m.fail();
    throw;
  }
}

void VideoEncoder::finish() {
  io::FileSet set;
  finish(set);
  set.commit();
}

void VideoEncoder::finish(io::FileSet& set) {
  Impl& m = *impl_;
  m.require_open("finish");
  try {
    if (m.next_pts == 0) throw std::logic_error(std::string(kWho) + ": finish() with no frames for '" + m.path + "'");
    m.ok(avcodec_send_frame(m.enc, nullptr), "flushing the encoder");
    m.drain();
    m.ok(av_write_trailer(m.fmt), "writing the MP4 index");
    m.ok(avio_closep(&m.fmt->pb), "closing the output");
    set.add(std::move(*m.file));
    m.file.reset();
    m.state = Impl::State::Finished;
    m.release();
  } catch (...) {
    m.fail();
    throw;
  }
}

int VideoEncoder::frames() const { return int(impl_->next_pts); }
const std::string& VideoEncoder::path() const { return impl_->path; }
const std::string& VideoEncoder::temp_path() const { return impl_->tmp; }
const std::string& VideoEncoder::codec() const { return impl_->codec_name; }

}  // namespace kneewalk::video
