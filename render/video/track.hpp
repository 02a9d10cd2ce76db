#pragma once
// What the renderers derive from the whole sample sequence rather than from one sample.
#include <cstddef>
#include <vector>

#include "geometry/pose.hpp"

namespace kneewalk::video {

// The hip's forward position smoothed over time, so the view glides instead of surging with
// every step. Because the renderers have the whole sequence, the smoother is a two-sided
// Gaussian-weighted local linear fit over time (width sigma_s seconds): it does not lag behind
// a walker at steady speed, it is exact at the ends of the sequence for uniform motion, and its
// weights depend on time only, so the camera path is the same at any frame rate up to sampling.
std::vector<double> follow_camera(const std::vector<AnimationSample>& samples, double sigma_s = 0.6);

// Where a support foot touched the ground: the contact point (below the foot centre) at the
// first sample of each step.
struct Footprint {
  double x = 0.0;
  int step = 0;
  std::size_t first_sample = 0;  // shown from this sample on
};
std::vector<Footprint> footprints(const std::vector<AnimationSample>& samples);

}  // namespace kneewalk::video
