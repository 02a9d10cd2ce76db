#pragma once
// The animation study: a subject's motion sampled at the video's frame times t = k / fps, as the
// poses and live-panel traces the video renderers draw. Its dataset (io/pose_table's animation
// columns plus a sidecar naming the trace labels and the frame rate) is what render/video reads;
// the renderers never run the simulation themselves.
//
//   auto cfg = kneewalk::study::animation::defaults(Subject::Gait);
//   cfg.seconds = 4;
//   const auto result = kneewalk::study::animation::run(cfg);
//   kneewalk::io::write_dataset("gait.csv", to_dataset(result, cfg), sidecar(result, cfg));
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/dfc.hpp"
#include "geometry/pose.hpp"
#include "io/dataset.hpp"
#include "model/kneed_biped.hpp"
#include "sim/walker.hpp"
#include "study/pendulum.hpp"

namespace kneewalk::study::animation {

enum class Subject {
  Gait,        // the kneed biped walking (by default its paper gait)
  Pendulum,    // Section 4's double pendulum: the swing leg hanging from a fixed hip
  Telescopic,  // the telescopic-leg biped of Fig. 3, walking its gait of Fig. 4
};
const char* to_string(Subject s);  // "gait", "pendulum", "telescopic"

// Frames a video may hold: 100 minutes at 60 fps. Refused before any work.
inline constexpr double kMaxFrames = 360000;

// The defaults a front end shows before it has a config.
inline constexpr double kDefaultFps = 60.0, kDefaultSeconds = 10.0;
inline constexpr const char* kTelescopicSpec = "paper/figures/fig04.toml";

struct AnimationConfig {
  Subject subject = Subject::Gait;
  sim::WalkerInputs model;     // the kneed biped's parameters (gait, pendulum)
  double fps = kDefaultFps;    // frames per second: samples are taken at t = k / fps
  // steps > 0: exactly that many whole steps (gait, telescopic), the last frame at or before the
  // last heel strike; otherwise round(seconds * fps) frames, as many steps as that takes (a walk
  // that fails only after the last frame is no failure).
  int steps = 0;
  double seconds = kDefaultSeconds;
  std::optional<Vec3> init;  // post-impact start (θ1, θ̇1, θ̇2); default: the subject's gait
  std::string spec = kTelescopicSpec;  // the telescopic gait's spec (its parameter file)
  double pendulum_theta0 = pendulum::Config{}.theta0;  // [rad] at rest with θ2 = θ3 = this
  double pendulum_lift = 0.05;   // [m] the pendulum's pivot above the leg length, to swing clear
  // The gait under delayed feedback control of A_m (analysis/dfc.hpp); the gait subject only.
  std::optional<analysis::dfc::Control> control;
};

// The defaults for a subject. The pendulum keeps Section 4 / Fig. 6's reference
// (paper/figures/fig06.toml): T_set = 1 s, δ = 0.
AnimationConfig defaults(Subject subject);

// round(seconds * fps) for a --seconds config; throws std::invalid_argument naming seconds and
// fps unless it is 1 to kMaxFrames. For a steps config, the worst case (every step lasting the
// walker's time limit) must be within kMaxFrames.
int frame_count(const AnimationConfig& cfg);
void check_steps(const AnimationConfig& cfg);

struct AnimationResult {
  std::vector<AnimationSample> frames;  // frames[k] at frames[0].pose.t + k / fps
  TraceLabels labels;                   // what `actuated` and `effort` are, with units
  Vec3 init = Vec3::Zero();             // where the walk started (gait, telescopic)
};

// Throws std::invalid_argument for a config that asks for the impossible (steps of the pendulum,
// a control of another subject than the gait, too many frames), std::runtime_error when the walk fails before the frames are there ("the
// walk ended at step N (t = ... s): <outcome>") or the telescopic gait is not found.
AnimationResult run(const AnimationConfig& cfg);

// The frames as rows (io/pose_table's animation columns) and the sidecar: subject, fps, trace
// labels and what made them.
io::Dataset to_dataset(const AnimationResult& result, const AnimationConfig& cfg);
nlohmann::json sidecar(const AnimationResult& result, const AnimationConfig& cfg);

}  // namespace kneewalk::study::animation
