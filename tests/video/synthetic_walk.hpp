#pragma once
// A plausible, deterministic walk for the video tests and benchmarks while the simulator is
// being written: the support leg rolls forward on its semicircular foot like an inverted
// pendulum, the swing leg swings through with a knee bend and strikes at the stance angle, and
// the legs swap at every step. Everything is a closed-form function of time, so any frame rate
// samples the same motion.
#include <cmath>
#include <numbers>
#include <vector>

#include "geometry/pose.hpp"

namespace kneewalk::video::testing {

struct WalkParams {
  double step_period = 0.7;                                   // s
  double stance_angle = 0.25;                                 // rad: the support leg goes from -this to +this
  double knee_peak = 0.65;                                    // rad of swing knee flexion
  double thigh = 0.3, shank = 0.2, foot_radius = 0.5;         // hip->knee->foot centre, sole below
  double hip_mass = 5.5, thigh_mass = 1.0, shank_mass = 4.0;  // kg
};

inline Vec2 along(Vec2 from, double length, double angle) {  // toward the hip side of `angle`
  return {from.x + length * std::sin(angle), from.z + length * std::cos(angle)};
}

inline AnimationSample walk_sample(double t, const WalkParams& w = {}) {
  const double a = w.stance_angle, leg = w.thigh + w.shank;
  const int step = int(std::floor(t / w.step_period));
  const double p = t / w.step_period - step;  // phase in [0, 1)
  // Each step the contact point advances by the roll of the foot plus the leg's stride.
  const double stride = 2.0 * w.foot_radius * a + 2.0 * leg * std::sin(a);
  const double contact0 = stride * step;

  // Inverted pendulum: slow over the top, faster at both ends.
  const double theta = a * std::sinh(1.2 * (2.0 * p - 1.0)) / std::sinh(1.2);
  const double smooth = p * p * (3.0 - 2.0 * p);
  const double phi = a - 2.0 * a * smooth;  // swing thigh, trailing -> leading
  const double kappa = p < 0.8 ? w.knee_peak * std::pow(std::sin(std::numbers::pi * p / 0.8), 2) : 0.0;

  AnimationSample s;
  WalkerPose& pose = s.pose;
  pose.t = t;
  pose.step = step;
  LegPose& st = pose.legs[0];
  st.support = true;
  st.foot_radius = w.foot_radius;
  st.shank_angle = theta;
  st.foot_centre = {contact0 + w.foot_radius * (theta + a), w.foot_radius};  // rolling, no slip
  st.knee = along(st.foot_centre, w.shank, theta);
  st.hip = along(st.knee, w.thigh, theta);

  LegPose& sw = pose.legs[1];
  sw.foot_radius = w.foot_radius;
  sw.hip = st.hip;
  sw.knee = along(sw.hip, -w.thigh, phi);
  sw.shank_angle = phi + kappa;  // the shank trails the thigh when the knee bends
  sw.foot_centre = along(sw.knee, -w.shank, sw.shank_angle);

  auto mid = [](Vec2 a, Vec2 b) { return Vec2{0.5 * (a.x + b.x), 0.5 * (a.z + b.z)}; };
  pose.masses = {{st.hip, w.hip_mass},
                 {mid(st.hip, st.knee), w.thigh_mass},
                 {mid(st.knee, st.foot_centre), w.shank_mass},
                 {mid(sw.hip, sw.knee), w.thigh_mass},
                 {mid(sw.knee, sw.foot_centre), w.shank_mass}};

  s.actuated = kappa * 180.0 / std::numbers::pi;  // degrees
  s.energy = 62.0 + 1.5 * smooth;                 // the knee motor adds what heel strike takes away
  s.effort = p < 0.8 ? 4.0 * std::sin(2.0 * std::numbers::pi * p / 0.8) : 0.0;
  return s;
}

// Samples at exact frame times t0 + k / fps, as the video driver expects.
inline std::vector<AnimationSample> synthetic_walk(double seconds, double fps, double t0 = 0.0,
                                                   const WalkParams& w = {}) {
  const int n = int(std::lround(seconds * fps));
  std::vector<AnimationSample> out;
  out.reserve(n);
  for (int k = 0; k < n; ++k) out.push_back(walk_sample(t0 + k / fps, w));
  return out;
}

}  // namespace kneewalk::video::testing
