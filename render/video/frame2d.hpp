#pragma once
// Side view of the walker drawn with Cairo: links, semicircular feet and point masses to scale,
// a ground with distance marks and past footprints, a camera following the hip, and a panel
// with time, step count and scrolling traces of the actuated coordinate, energy and the
// actuator's effort (named by TraceLabels).
#include <array>
#include <memory>
#include <vector>

#include "frame_renderer.hpp"
#include "geometry/interval.hpp"
#include "geometry/pose.hpp"
#include "track.hpp"

namespace kneewalk::video {

class Renderer2D final : public FrameRenderer {
 public:
  // Throws std::invalid_argument for an empty sequence or a non-positive size.
  Renderer2D(std::vector<AnimationSample> samples, int width, int height, TraceLabels labels = {});
  ~Renderer2D() override;

  int width() const override { return width_; }
  int height() const override { return height_; }
  std::size_t size() const override { return samples_.size(); }
  void render(std::size_t index, std::uint8_t* out_rgba, std::ptrdiff_t stride) override;

  const std::vector<Footprint>& footprints() const { return footprints_; }
  // Pixel coordinates (x right, y down) of a world point in frame `index`.
  std::array<double, 2> to_pixel(std::size_t index, Vec2 world) const;

  static constexpr double kTraceWindowS = 4.0;  // seconds of history in the panel's traces

 private:
  struct Cairo;
  struct Trace;

  void draw_ground(std::size_t index) const;
  void draw_walker(std::size_t index) const;
  void draw_panel(std::size_t index) const;
  void draw_trace(std::size_t index, double x, double y, double w, double h, const Trace& trace) const;

  std::vector<AnimationSample> samples_;
  TraceLabels labels_;
  int width_, height_;
  std::vector<double> camera_x_;
  std::vector<Footprint> footprints_;
  Interval actuated_, energy_, effort_;
  // Layout in pixels, fixed for the whole video.
  double unit_, metre_, ground_y_, walker_x_;
  std::array<double, 4> panel_;  // x, y, w, h
  std::unique_ptr<Cairo> cairo_;
};

}  // namespace kneewalk::video
