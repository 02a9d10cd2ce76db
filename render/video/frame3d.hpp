#pragma once
// The walker as shaded solids, rendered off-screen with OSMesa (legacy fixed-function GL):
// capsule links, feet as thick half-discs, a hip block, a gridded ground plane with a soft
// shadow, two lights, and a three-quarter camera that follows the walker. The sagittal plane
// is x forward, z up; the two legs sit at y = -+kLegOffset so they do not overlap.
#include <memory>
#include <vector>

#include "frame_renderer.hpp"
#include "geometry/pose.hpp"
#include "track.hpp"

namespace kneewalk::video {

// Where the samples of supersampling go (supersample > 1).
enum class Supersampling {
  // Every pixel at supersample x supersample samples, box-filtered: the old default renderer.
  Whole,
  // Only the layer with geometric edges, the walker and the footprints, is supersampled and
  // composited by its coverage over a background (sky gradient, mipmapped ground, blurred
  // shadow) drawn at one sample per pixel: the background has no edges to alias, yet filling
  // it was most of the cost of Whole at supersample 2. Pixels the walker covers fully are the
  // bytes Whole gives; its edges get the same coverage samples. The ground is looked up at the
  // mipmap level Whole's samples use, blended between levels.
  Edges,
};

class Renderer3D final : public FrameRenderer {
 public:
  static constexpr double kLegOffset = 0.1;  // m, lateral distance of each leg from the centre

  // supersample: render at that many times the size in each direction and box-filter down
  // (1 = no anti-aliasing), where `mode` says. Throws std::invalid_argument for an empty
  // sequence, a bad size or mode, std::runtime_error if OSMesa cannot create a context.
  Renderer3D(std::vector<AnimationSample> samples, int width, int height, int supersample = 2,
             Supersampling mode = Supersampling::Edges);
  ~Renderer3D() override;

  int width() const override { return width_; }
  int height() const override { return height_; }
  std::size_t size() const override { return samples_.size(); }
  void render(std::size_t index, std::uint8_t* out_rgba, std::ptrdiff_t stride) override;

  // Lateral position of a leg: each physical leg keeps its side while roles swap every step.
  static double leg_y(int role, int step);

 private:
  struct Gl;

  std::vector<AnimationSample> samples_;
  int width_, height_, supersample_;
  Supersampling mode_;
  std::vector<double> camera_x_;
  std::vector<Footprint> footprints_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace kneewalk::video
