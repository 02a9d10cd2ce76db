#include "sim/walker.hpp"

#include "sim/kneed_step.hpp"

namespace kneewalk::sim {

Walker::Walker(const BipedParams& p, const ReferenceParams& ref, const SimOptions& opt)
    : model_(p), ref_(ref), opt_(opt) {
  ref_.validate();
}

StepResult Walker::step(const JointState& start, double x_foot, double t0, Sampler* sampler, Ground ground) const {
  return step(opt_, start, x_foot, t0, sampler, ground);
}

StepResult Walker::step(const SimOptions& opt, const JointState& start, double x_foot, double t0, Sampler* sampler,
                        Ground ground) const {
  return kneed_step(KneedSystem<>(model_, ref_, opt, nullptr, ground), start, x_foot, t0, sampler);
}

StepResult Walker::step_with_sensitivity(const Vec3& s, bool parameters, StepSensitivity& sens) const {
  return step_with_sensitivity(opt_, s, parameters, sens);
}

StepResult Walker::step_with_sensitivity(const SimOptions& opt, const Vec3& s, bool parameters,
                                         StepSensitivity& sens) const {
  Sampler* const no_sampler = nullptr;
  if (parameters)
    return kneed_step(KneedSystem<kSectionColumns + kParamColumns>(model_, ref_, opt, &sens), from_section(s), 0.0, 0.0,
                      no_sampler);
  return kneed_step(KneedSystem<kSectionColumns>(model_, ref_, opt, &sens), from_section(s), 0.0, 0.0, no_sampler);
}

WalkResult walk(const Walker& w, const JointState& start, int n, Sampler* sampler) {
  return walk_steps(w, start, n, sampler);
}

WalkResult walk_terrain(const Walker& w, const JointState& start, std::span<const double> heights, Sampler* sampler) {
  return walk_steps_with(start, static_cast<int>(heights.size()), sampler,
                         [&](int i, const JointState& s, double x_foot, double t) {
                           return w.step(s, x_foot, t, sampler, terrain_ground(heights, i));
                         });
}

Ground terrain_ground(std::span<const double> heights, int i) {
  const double behind = i == 0 ? 0.0 : -heights[static_cast<std::size_t>(i) - 1];
  return {behind, heights[static_cast<std::size_t>(i)]};
}

JointState from_section(const Vec3& s) { return {{s[0], -s[0], -s[0]}, {s[1], s[2], s[2]}}; }

Vec3 to_section(const JointState& j) { return {j.th[0], j.dth[0], j.dth[1]}; }

}  // namespace kneewalk::sim
