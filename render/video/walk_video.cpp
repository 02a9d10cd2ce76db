#include "walk_video.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "frame2d.hpp"
#include "frame3d.hpp"

namespace kneewalk::video {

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
      throw std::invalid_argument("render_walk_video: sample " + std::to_string(k) + " is at t = " +
                                  std::to_string(samples[k].pose.t) + " s but frame " +
                                  std::to_string(k) + " is at " + std::to_string(expected) +
                                  " s; resample the motion at " + std::to_string(opt.fps) + " fps");
  }

  std::unique_ptr<FrameRenderer> renderer;
  if (opt.view == VideoOptions::ThreeD)
    renderer = std::make_unique<Renderer3D>(samples, opt.width, opt.height, opt.supersample);
  else
    renderer = std::make_unique<Renderer2D>(samples, opt.width, opt.height);

  const std::ptrdiff_t stride = std::ptrdiff_t(4) * opt.width;
  std::vector<std::uint8_t> frame(std::size_t(stride) * opt.height);
  const int total = int(samples.size());
  for (int k = 0; k < total; ++k) {
    renderer->render(std::size_t(k), frame.data(), stride);
    encoder.push_frame(frame.data(), stride);
    if (opt.progress) opt.progress(k + 1, total);
  }
  encoder.finish();
}

}  // namespace kneewalk::video
