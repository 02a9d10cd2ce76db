#include "walk_video.hpp"

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <nlohmann/json.hpp>

#include "frame2d.hpp"
#include "frame3d.hpp"
#include "io/atomic_file.hpp"
#include "io/pose_table.hpp"

namespace kneewalk::video {
namespace {

using Frame = std::vector<std::uint8_t>;

// Frames handed from the rendering thread to the encoding thread through a fixed set of
// buffers: the renderer blocks when all are full, the encoder when none is ready. Either side
// stops the other by failing (the encoder's exception is kept for the renderer to rethrow).
class FramePipe {
 public:
  FramePipe(std::size_t buffers, std::size_t bytes) {
    for (std::size_t i = 0; i < buffers; ++i) free_.push_back(std::make_unique<Frame>(bytes));
  }

  // Renderer side. Null when the encoder has failed.
  std::unique_ptr<Frame> take_free() {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [&] { return !free_.empty() || error_; });
    if (error_) return nullptr;
    auto f = std::move(free_.front());
    free_.pop_front();
    return f;
  }
  void put_full(std::unique_ptr<Frame> f) {
    {
      std::lock_guard lock(mutex_);
      full_.push_back(std::move(f));
    }
    cv_.notify_all();
  }
  void close() {  // no more frames (after the last one, or because rendering failed)
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    cv_.notify_all();
  }

  // Encoder side. Null when closed and drained.
  std::unique_ptr<Frame> take_full() {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [&] { return !full_.empty() || closed_; });
    if (full_.empty()) return nullptr;
    auto f = std::move(full_.front());
    full_.pop_front();
    return f;
  }
  void put_free(std::unique_ptr<Frame> f) {
    {
      std::lock_guard lock(mutex_);
      free_.push_back(std::move(f));
    }
    cv_.notify_all();
  }
  void fail(std::exception_ptr e) {
    {
      std::lock_guard lock(mutex_);
      error_ = std::move(e);
    }
    cv_.notify_all();
  }
  std::exception_ptr error() {
    std::lock_guard lock(mutex_);
    return error_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::unique_ptr<Frame>> free_, full_;
  bool closed_ = false;
  std::exception_ptr error_;
};

// RGBA bytes (the frames' order) as PNG bytes, through Cairo's native-endian ARGB.
std::string png_of_rgba(const std::uint8_t* rgba, int width, int height) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  unsigned char* dst = cairo_image_surface_get_data(s);
  const int dst_stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(dst + std::ptrdiff_t(y) * dst_stride);
    const std::uint8_t* p = rgba + std::ptrdiff_t(y) * width * 4;
    for (int x = 0; x < width; ++x, p += 4) row[x] = (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
  }
  cairo_surface_mark_dirty(s);
  std::string png;
  const cairo_status_t st = cairo_surface_write_to_png_stream(
      s,
      [](void* out, const unsigned char* data, unsigned int n) {
        static_cast<std::string*>(out)->append(reinterpret_cast<const char*>(data), n);
        return CAIRO_STATUS_SUCCESS;
      },
      &png);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string("poster frame: ") + cairo_status_to_string(st));
  return png;
}

}  // namespace

void render_walk_video(const std::vector<AnimationSample>& samples, const VideoOptions& opt) {
  if (samples.empty()) throw std::invalid_argument("render_walk_video: no samples to render");
  // Opening the encoder first validates size, fps and path before any rendering work.
  EncoderOptions enc = opt.encoder;
  enc.input = PixelOrder::RGBA;
  VideoEncoder encoder(opt.out, opt.width, opt.height, opt.fps, enc);

  const double t0 = samples.front().pose.t;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double expected = t0 + double(k) / opt.fps;
    if (!(std::abs(samples[k].pose.t - expected) <= 0.25 / opt.fps))
      throw std::invalid_argument("render_walk_video: sample " + std::to_string(k) +
                                  " is at t = " + std::to_string(samples[k].pose.t) + " s but frame " +
                                  std::to_string(k) + " is at " + std::to_string(expected) +
                                  " s; resample the motion at " + std::to_string(opt.fps) + " fps");
  }

  std::unique_ptr<FrameRenderer> renderer;
  if (opt.view == VideoOptions::ThreeD)
    renderer = std::make_unique<Renderer3D>(samples, opt.width, opt.height, opt.supersample, opt.supersampling);
  else
    renderer = std::make_unique<Renderer2D>(samples, opt.width, opt.height, opt.traces);

  const std::ptrdiff_t stride = std::ptrdiff_t(4) * opt.width;
  const std::size_t bytes = std::size_t(stride) * opt.height;
  const int total = int(samples.size());
  std::string poster_png;
  if (!opt.poster.empty()) {
    Frame first(bytes);
    renderer->render(0, first.data(), stride);
    poster_png = png_of_rgba(first.data(), opt.width, opt.height);
  }
  const auto finish = [&] {
    io::FileSet alone;
    io::FileSet& set = opt.companions ? *opt.companions : alone;
    if (!opt.poster.empty()) set.add(opt.poster, poster_png);
    encoder.finish(set);
    set.commit();
  };

  if (!opt.overlap) {
    Frame frame(bytes);
    for (int k = 0; k < total; ++k) {
      renderer->render(std::size_t(k), frame.data(), stride);
      encoder.push_frame(frame.data(), stride);
      if (opt.progress) opt.progress(k + 1, total);
    }
    finish();
    return;
  }

  // Rendering stays on this thread (it owns the renderer's GL context); encoding runs beside it.
  FramePipe pipe(4, bytes);
  std::thread encoding([&] {
    try {
      while (auto f = pipe.take_full()) {
        encoder.push_frame(f->data(), stride);
        pipe.put_free(std::move(f));
      }
    } catch (...) {
      pipe.fail(std::current_exception());
    }
  });
  try {
    for (int k = 0; k < total; ++k) {
      auto f = pipe.take_free();
      if (!f) break;  // the encoder failed: its error is rethrown below
      renderer->render(std::size_t(k), f->data(), stride);
      pipe.put_full(std::move(f));
      if (opt.progress) opt.progress(k + 1, total);
    }
  } catch (...) {
    pipe.close();
    encoding.join();
    throw;  // ~VideoEncoder discards the temporary file
  }
  pipe.close();
  encoding.join();
  if (auto e = pipe.error()) std::rethrow_exception(e);
  finish();
}

void render_animation(const io::Dataset& table, const nlohmann::json& sidecar, VideoOptions opt) {
  if (!sidecar.is_object() || !sidecar.contains("fps") || !sidecar["fps"].is_number())
    throw std::runtime_error("animation sidecar: fps is missing or not a number");
  if (!sidecar.contains("traces")) throw std::runtime_error("animation sidecar: traces is missing");
  opt.fps = sidecar["fps"].get<double>();
  opt.traces = io::trace_labels(sidecar["traces"]);
  render_walk_video(io::read_animation(table), opt);
}

}  // namespace kneewalk::video
