#include "study/animation.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <nlohmann/json.hpp>

#include "analysis/gait.hpp"
#include "io/pose_table.hpp"
#include "study/params_json.hpp"
#include "study/pendulum.hpp"
#include "model/fields.hpp"
#include "sim/double_pendulum.hpp"
#include "sim/telescopic_walker.hpp"

namespace kneewalk::study::animation {
namespace {

std::string text(double v) { return format_number(v); }  // %g: no 17-digit numbers in messages

// Walks whole steps from `start`, one at a time with one sampler, until `done` says the frames
// are there or `steps` steps are walked (steps <= 0: no limit). A step that fails before then
// ends the walk with an error; one after the last frame is never taken.
template <class SampleT, class Walker, class State, class ToFrame>
std::vector<AnimationSample> walk_frames(const AnimationConfig& cfg, int n_frames, Walker&& w, State s,
                                         ToFrame&& to_frame) {
  std::vector<AnimationSample> out;
  sim::BasicSampler<SampleT> sampler;
  sampler.dt = 1.0 / cfg.fps;
  sampler.emit = [&](const SampleT& sample) {
    if (n_frames > 0 && int(out.size()) >= n_frames) return;
    out.push_back(to_frame(sample));
  };
  double x_foot = 0.0, t = 0.0;
  for (int i = 0; cfg.steps > 0 ? i < cfg.steps : int(out.size()) < n_frames; ++i) {
    sampler.step = i;
    const auto r = w.step(s, x_foot, t, &sampler);
    t += r.duration;
    if (r.outcome != sim::Outcome::Walked && (cfg.steps > 0 || int(out.size()) < n_frames))
      throw std::runtime_error("the walk ended at step " + std::to_string(i + 1) + " (t = " + std::to_string(t) +
                               " s): " + std::string(sim::to_string(r.outcome)));
    s = r.next;
    x_foot = r.x_foot_next;
  }
  return out;
}

std::vector<AnimationSample> gait_frames(const AnimationConfig& cfg, int n_frames, const Vec3& init) {
  const sim::Walker w(cfg.model.params, cfg.model.ref, cfg.model.sim());
  const KneedBiped& model = w.model();
  auto to_frame = [&](const sim::Sample& s) {
    AnimationSample f;
    f.pose = pose(model, s.state.th, s.x_foot, s.t, s.step);
    f.actuated = (s.state.th[2] - s.state.th[1]) * 180.0 / std::numbers::pi;
    f.energy = s.energy;
    f.effort = s.torque;
    return f;
  };
  if (cfg.control)
    return walk_frames<sim::Sample>(cfg, n_frames, analysis::dfc::ControlledStepper(w, *cfg.control),
                                    sim::from_section(init), to_frame);
  return walk_frames<sim::Sample>(cfg, n_frames, w, sim::from_section(init), to_frame);
}

// The telescopic gait of Fig. 4, from its fixed point (Newton from the config's start) unless
// init is given.
std::vector<AnimationSample> telescopic_frames(const AnimationConfig& cfg, int n_frames, Vec3& init) {
  const sim::TelescopicWalker w = telescopic::walker(cfg.telescopic.setup);
  if (cfg.init) {
    init = *cfg.init;
  } else {
    const auto fp = telescopic::gait(cfg.telescopic, w);
    if (!fp.converged)
      throw std::runtime_error("no telescopic gait near " + cfg.telescopic.source + "'s simulation.start");
    init = fp.x;
  }
  const TelescopicParams& p = cfg.telescopic.setup.params;
  return walk_frames<sim::TelescopicSample>(cfg, n_frames, w, sim::telescopic_from_section(init),
                                            [&](const sim::TelescopicSample& s) {
                                              AnimationSample f;
                                              f.pose = telescopic_pose(p, s.state.th, s.b.b, s.x_foot, s.t, s.step);
                                              f.actuated = p.l - p.b1 + s.b.b;  // the swing leg shortens with its mass
                                              f.energy = s.energy;
                                              f.effort = s.force;
                                              return f;
                                            });
}

// Section 4's double pendulum: the swing leg hanging from the hip, which is held on a fixed
// vertical stand (drawn as the support leg, a plain rod down to the ground). The pivot is
// raised a little above the leg length so the straightened leg swings clear of the ground.
std::vector<AnimationSample> pendulum_frames(const AnimationConfig& cfg, int n_frames) {
  const KneedBiped model(cfg.model.params);
  cfg.model.ref.validate();
  const double dt = 1.0 / cfg.fps;
  const sim::PendulumRun run = pendulum::run({.params = cfg.model.params,
                                              .ref = cfg.model.ref,
                                              .theta0 = cfg.pendulum_theta0,
                                              .t_end = (n_frames - 1) * dt,
                                              .dt = dt})
                                   .run;
  std::vector<AnimationSample> out;
  for (const sim::PendulumSample& s : run.samples) {
    if (int(out.size()) >= n_frames) break;
    AnimationSample f;
    f.pose = pose(model, Vec3{0.0, s.th2, s.th3}, 0.0, s.t, 0);
    for (LegPose& leg : f.pose.legs)
      for (Vec2* p : {&leg.hip, &leg.knee, &leg.foot_centre}) p->z += cfg.pendulum_lift;
    for (PointMass& m : f.pose.masses) m.pos.z += cfg.pendulum_lift;
    LegPose& stand = f.pose.legs[0];
    stand.foot_centre = {stand.hip.x, 0.0};
    stand.knee = {stand.hip.x, 0.5 * stand.hip.z};
    stand.foot_radius = 0.0;
    stand.shank_angle = 0.0;
    f.pose.masses.erase(f.pose.masses.begin());  // the stance leg's mass: the stand is no part
    f.actuated = (s.th3 - s.th2) * 180.0 / std::numbers::pi;
    f.energy = s.energy;
    f.effort = s.torque;
    out.push_back(std::move(f));
  }
  if (int(out.size()) != n_frames)
    throw std::runtime_error("the pendulum simulation gave " + std::to_string(out.size()) + " frames instead of " +
                             std::to_string(n_frames));
  return out;
}

}  // namespace

const char* to_string(Subject s) {
  switch (s) {
    case Subject::Gait: return "gait";
    case Subject::Pendulum: return "pendulum";
    case Subject::Telescopic: return "telescopic";
  }
  return "?";
}

AnimationConfig defaults(Subject subject) {
  AnimationConfig c;
  c.subject = subject;
  if (subject == Subject::Pendulum) {
    c.model.ref = pendulum::Config{}.ref;
  }
  return c;
}

int frame_count(const AnimationConfig& cfg) {
  const double n = std::round(cfg.seconds * cfg.fps);
  if (!(n >= 1.0 && n <= kMaxFrames))
    throw FrameLimitError("seconds", text(cfg.seconds), text(cfg.fps),
                          "gives " + text(n) + " frames; a video holds 1 to " + text(kMaxFrames));
  return int(n);
}

void check_steps(const AnimationConfig& cfg) {
  const double worst = cfg.steps * cfg.model.sim().max_step_time * cfg.fps;
  if (worst > kMaxFrames)
    throw FrameLimitError("steps", std::to_string(cfg.steps), text(cfg.fps),
                          "may need up to " + text(worst) + " frames, over the limit of " + text(kMaxFrames));
}

AnimationResult run(const AnimationConfig& cfg) {
  if (!(cfg.fps > 0.0)) throw FieldError("fps", text(cfg.fps) + " must be positive");
  if (cfg.subject == Subject::Pendulum && cfg.steps > 0)
    throw FieldError("steps", std::to_string(cfg.steps) + ": the pendulum takes no steps; give seconds");
  if (cfg.control && cfg.subject != Subject::Gait)
    throw FieldError("control", "is for the gait subject only (the delayed feedback control of A_m)");
  if (cfg.steps > 0) check_steps(cfg);
  const int n_frames = cfg.steps > 0 ? 0 : frame_count(cfg);
  AnimationResult r;
  r.config = cfg;
  switch (cfg.subject) {
    case Subject::Gait:
      r.init = cfg.init.value_or(analysis::paper_fixed_point());
      r.frames = gait_frames(cfg, n_frames, r.init);
      break;
    case Subject::Telescopic:
      r.frames = telescopic_frames(cfg, n_frames, r.init);
      r.labels = {.actuated = "swing leg length",
                  .actuated_format = "%.3f m",
                  .effort = "actuator force",
                  .effort_format = "%.1f N"};
      break;
    case Subject::Pendulum: r.frames = pendulum_frames(cfg, n_frames); break;
  }
  if (r.frames.empty()) throw std::runtime_error("the simulation gave no frames");
  return r;
}

io::Dataset to_dataset(const AnimationResult& result) { return io::animation_table(result.frames); }

nlohmann::json sidecar(const AnimationResult& result) {
  const AnimationConfig& cfg = result.config;
  nlohmann::json j{{"study", "animation"},
                   {"subject", to_string(cfg.subject)},
                   {"fps", cfg.fps},
                   {"frames", result.frames.size()},
                   {"traces", io::to_json(result.labels)}};
  if (cfg.steps > 0)
    j["steps"] = cfg.steps;
  else
    j["seconds"] = cfg.seconds;
  switch (cfg.subject) {
    case Subject::Gait:
      j["model"] = to_json(cfg.model.params);
      j["reference"] = to_json(cfg.model.ref);
      j["scuffing"] = sim::to_string(cfg.model.scuffing);
      j["init"] = {result.init[0], result.init[1], result.init[2]};
      if (cfg.control) j["dfc"] = analysis::dfc::to_json(*cfg.control);
      break;
    case Subject::Telescopic:
      j["spec"] = cfg.telescopic.source;
      j["init"] = {result.init[0], result.init[1], result.init[2]};
      break;
    case Subject::Pendulum:
      j["model"] = to_json(cfg.model.params);
      j["reference"] = to_json(cfg.model.ref);
      j["theta0"] = cfg.pendulum_theta0;
      j["lift"] = cfg.pendulum_lift;
      break;
  }
  return j;
}

}  // namespace kneewalk::study::animation
