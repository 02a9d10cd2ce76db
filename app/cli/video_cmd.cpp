// `kneewalk video`: an MP4 of the gait, of Section 4's double pendulum or of the telescopic-leg
// biped of Fig. 3, rendered headlessly. Frames are the simulation's dense output sampled at the
// exact video times t = k / fps.
#include <cmath>
#include <memory>
#include <numbers>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/gait.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "figures/telescopic_spec.hpp"
#include "io/progress.hpp"
#include "sim/double_pendulum.hpp"
#include "sim/telescopic_walker.hpp"
#include "video/walk_video.hpp"

namespace kneewalk::cli {

namespace {

struct VideoArgs {
  ModelOptions model;
  std::string out;
  int steps = 0;
  double seconds = 0.0;
  double fps = 60.0;
  std::string size = "1280x720";
  std::string view = "2d";
  std::string subject = "gait";
  std::string init;
  std::string spec = "paper/figures/fig04.toml";  // the telescopic gait
  std::vector<const CLI::Option*> model_options;  // the kneed biped's, refused for the telescopic one
  // Section 4 / Fig. 6's assumptions for the double pendulum (paper/figures/fig06.toml).
  static constexpr double kPendulumTheta0 = 0.4, kPendulumTset = 1.0, kPendulumDelta = 0.0;
  static constexpr double kDefaultSeconds = 10.0;
};

struct Size {
  int width, height;
};

// "WxH" with both sides even, positive and within the encoder's limit; errors name --size.
Size parse_size(const std::string& text) {
  static const std::regex form(R"(([0-9]{1,6})[xX]([0-9]{1,6}))");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw CLI::ValidationError("--size", "expected WIDTHxHEIGHT, e.g. 1280x720, got '" + text + "'");
  const Size s{std::stoi(m[1]), std::stoi(m[2])};
  for (auto [name, v] : {std::pair{"width", s.width}, std::pair{"height", s.height}}) {
    const std::string what = "--size " + text + ": " + name + " " + std::to_string(v);
    if (v <= 0) throw CLI::ValidationError(what + " must be positive");
    if (v % 2 != 0) throw CLI::ValidationError(what + " must be even (yuv420p halves chroma)");
    if (v > video::kMaxVideoSize)
      throw CLI::ValidationError(what + " exceeds " + std::to_string(video::kMaxVideoSize));
  }
  return s;
}

// Frames a video may hold: 100 minutes at 60 fps. Refused before any work.
constexpr double kMaxFrames = 360000;

int frame_count(double seconds, double fps) {
  const double n = std::round(seconds * fps);
  if (!(n >= 1.0 && n <= kMaxFrames))
    throw CLI::ValidationError("--seconds " + format_number(seconds) + " at --fps " + format_number(fps) + " gives " +
                               format_number(n) + " frames; a video holds 1 to " + format_number(kMaxFrames));
  return int(n);
}

// --steps: each step may last up to the walker's time limit, so that bounds the frames.
void check_step_frames(int steps, double fps, double max_step_time) {
  const double worst = steps * max_step_time * fps;
  if (worst > kMaxFrames)
    throw CLI::ValidationError("--steps " + std::to_string(steps) + " at --fps " + format_number(fps) +
                               " may need up to " + format_number(worst) + " frames, over the limit of " +
                               format_number(kMaxFrames));
}

// A walk rendered as `steps` whole steps, or as the first n_frames frames of as many steps as that
// takes (a walk that fails only after the last frame is not an error). to_frame turns the
// walker's samples (SampleT) into frames.
template <class SampleT, class Walker, class State, class ToFrame>
std::vector<AnimationSample> walk_frames(const VideoArgs& a, int n_frames, const Walker& w,
                                         const State& start, ToFrame&& to_frame) {
  std::vector<AnimationSample> out;
  auto walk = [&](int steps) {
    out.clear();
    sim::BasicSampler<SampleT> sampler;
    sampler.dt = 1.0 / a.fps;
    sampler.emit = [&](const SampleT& s) {
      if (n_frames > 0 && int(out.size()) >= n_frames) return;
      out.push_back(to_frame(s));
    };
    return sim::walk(w, start, steps, &sampler);
  };
  auto failed = [&](const auto& r) {
    return std::runtime_error("the walk ended at step " + std::to_string(r.steps.size()) + " (t = " +
                              std::to_string(r.end_time) + " s): " +
                              std::string(sim::to_string(r.outcome)) + "; " + a.out +
                              " not written");
  };
  if (n_frames == 0) {  // --steps
    const auto r = walk(a.steps);
    if (r.outcome != sim::Outcome::Walked) throw failed(r);
    return out;
  }
  // --seconds: guess the steps from the first one's period, double until the frames are there.
  const double needed = (n_frames - 1) / a.fps;
  auto r = walk(1);
  if (int(out.size()) >= n_frames) return out;
  if (r.outcome != sim::Outcome::Walked) throw failed(r);
  int steps = int(std::ceil(needed / std::max(r.end_time, 0.05))) + 2;
  for (;;) {
    r = walk(steps);
    if (int(out.size()) >= n_frames) return out;  // the frames came before any failure
    if (r.outcome != sim::Outcome::Walked) throw failed(r);
    steps *= 2;
  }
}

std::vector<AnimationSample> gait_samples(const VideoArgs& a, int n_frames) {
  const sim::Walker w(a.model.params, a.model.ref, a.model.sim());
  const Vec3 init = a.init.empty() ? analysis::paper_fixed_point() : parse_triple(a.init, "--init");
  const KneedBiped& model = w.model();
  return walk_frames<sim::Sample>(a, n_frames, w, sim::from_section(init), [&](const sim::Sample& s) {
    AnimationSample f;
    f.pose = pose(model, s.state.th, s.x_foot, s.t, s.step);
    f.actuated = (s.state.th[2] - s.state.th[1]) * 180.0 / std::numbers::pi;
    f.energy = s.energy;
    f.effort = s.torque;
    return f;
  });
}

// The telescopic gait of Fig. 4: its spec names the parameter file (paper/telescopic.toml) and
// holds Newton's guess for the fixed point, from which the walk starts unless --init is given.
std::vector<AnimationSample> telescopic_samples(const VideoArgs& a, int n_frames) {
  const figures::Spec spec = figures::Spec::load(a.spec);
  const figures::TelescopicSetup setup = figures::telescopic_setup(spec);
  const sim::TelescopicWalker w = figures::telescopic_walker(setup);
  Vec3 init;
  if (a.init.empty()) {
    const auto fp = figures::telescopic_gait(spec, w);
    if (!fp.converged)
      throw std::runtime_error("no telescopic gait near " + spec.path() + "'s simulation.start; " + a.out +
                               " not written");
    init = fp.x;
  } else {
    init = parse_triple(a.init, "--init");
  }
  const TelescopicParams& p = setup.params;
  return walk_frames<sim::TelescopicSample>(
      a, n_frames, w, sim::telescopic_from_section(init), [&](const sim::TelescopicSample& s) {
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
std::vector<AnimationSample> pendulum_samples(const VideoArgs& a, const ReferenceParams& ref,
                                              int n_frames) {
  const KneedBiped model(a.model.params);
  ref.validate();
  const double dt = 1.0 / a.fps;
  const sim::PendulumRun run = sim::simulate_double_pendulum(
      model, ref, VideoArgs::kPendulumTheta0, (n_frames - 1) * dt, dt);
  const double lift = 0.05;  // m
  std::vector<AnimationSample> out;
  for (const sim::PendulumSample& s : run.samples) {
    if (int(out.size()) >= n_frames) break;
    AnimationSample f;
    f.pose = pose(model, Vec3{0.0, s.th2, s.th3}, 0.0, s.t, 0);
    for (LegPose& leg : f.pose.legs)
      for (Vec2* p : {&leg.hip, &leg.knee, &leg.foot_centre}) p->z += lift;
    for (PointMass& m : f.pose.masses) m.pos.z += lift;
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
    throw std::runtime_error("the pendulum simulation gave " + std::to_string(out.size()) +
                             " frames instead of " + std::to_string(n_frames));
  return out;
}

void run(const VideoArgs& a, const CLI::App& cmd) {
  const Size size = parse_size(a.size);
  const bool pendulum = a.subject == "pendulum", telescopic = a.subject == "telescopic";
  if (pendulum && cmd.count("--steps"))
    throw CLI::ValidationError("--steps", "the pendulum takes no steps; give --seconds");
  if (pendulum && cmd.count("--init"))
    throw CLI::ValidationError("--init", "the pendulum starts at rest; --init is for the gait");
  if (!telescopic && cmd.count("--spec"))
    throw CLI::ValidationError("--spec", "is for --subject telescopic");
  if (telescopic) {
    if (a.view == "3d")
      throw CLI::ValidationError("--view", "3d draws kneed legs only (no masses); the telescopic biped has --view 2d");
    for (const CLI::Option* o : a.model_options)
      if (o->count())
        throw CLI::ValidationError(o->get_name(), "is a kneed-biped option; the telescopic biped takes its "
                                                  "parameters from --spec");
  }
  if (a.steps > 0) check_step_frames(a.steps, a.fps, a.model.sim().max_step_time);
  const int n_frames =
      a.steps > 0 ? 0
                  : frame_count(cmd.count("--seconds") ? a.seconds : VideoArgs::kDefaultSeconds,
                                a.fps);

  video::VideoOptions opt;
  std::vector<AnimationSample> samples;
  if (pendulum) {
    ReferenceParams ref = a.model.ref;
    if (!cmd.count("--Tset")) ref.Tset = VideoArgs::kPendulumTset;
    if (!cmd.count("--delta")) ref.delta = VideoArgs::kPendulumDelta;
    samples = pendulum_samples(a, ref, n_frames);
  } else if (telescopic) {
    samples = telescopic_samples(a, n_frames);
    opt.traces = {.actuated = "swing leg length", .actuated_format = "%.3f m", .effort = "actuator force",
                  .effort_format = "%.1f N"};
  } else {
    samples = gait_samples(a, n_frames);
  }
  if (samples.empty())
    throw std::runtime_error("the simulation gave no frames; " + a.out + " not written");

  opt.out = a.out;
  opt.width = size.width;
  opt.height = size.height;
  opt.fps = a.fps;
  opt.view = a.view == "3d" ? video::VideoOptions::ThreeD : video::VideoOptions::TwoD;
  io::Progress progress("video " + a.out, samples.size());
  opt.progress = [&](int, int) { progress.advance(); };
  video::render_walk_video(samples, opt);
}

}  // namespace

void register_video(CLI::App& app) {
  auto a = std::make_shared<VideoArgs>();
  CLI::App* cmd =
      app.add_subcommand("video", "render the gait (or the double pendulum, or the telescopic biped) to MP4");
  const std::size_t before = cmd->get_options().size();
  add_model_options(*cmd, a->model);
  const auto options = cmd->get_options();
  a->model_options.assign(options.begin() + std::ptrdiff_t(before), options.end());
  cmd->add_option("--out", a->out, "output MP4 file")->required();
  auto* steps = cmd->add_option("--steps", a->steps, "number of steps to show")
                    ->check(in(Range::count(1, 1e5)));
  cmd->add_option("--seconds", a->seconds, "length of the video [s] (default 10)")
      ->check(in({.lo = 0.0, .hi = 1e5, .lo_open = true}))
      ->excludes(steps);
  cmd->add_option("--fps", a->fps, "frames per second")
      ->check(in({.lo = 0.0, .hi = video::kMaxVideoFps, .lo_open = true}))
      ->capture_default_str();
  cmd->add_option("--size", a->size, "frame size WIDTHxHEIGHT (even numbers)")->capture_default_str();
  cmd->add_option("--view", a->view, "2d (Cairo side view) or 3d (OpenGL solids)")
      ->check(CLI::IsMember({"2d", "3d"}))
      ->capture_default_str();
  cmd->add_option("--subject", a->subject,
                  "gait, pendulum (Section 4's double pendulum) or telescopic (the biped of Fig. 3)")
      ->check(CLI::IsMember({"gait", "pendulum", "telescopic"}))
      ->capture_default_str();
  cmd->add_option("--init", a->init, "post-impact start th1,dth1,dth2 (default: the gait's fixed point)");
  cmd->add_option("--spec", a->spec, "the telescopic gait's spec (names its parameter file)")
      ->capture_default_str();
  cmd->callback([a, cmd] { run(*a, *cmd); });
}

}  // namespace kneewalk::cli
