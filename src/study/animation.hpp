#pragma once
// The animation study: a subject's motion sampled at the video's frame times t = k / fps, as the
// poses and live-panel traces the video renderers draw. Its dataset (io/pose_table's animation
// columns plus a sidecar naming the trace labels and the frame rate) is what render/video reads;
// the renderers never run the simulation themselves.
//
//   auto cfg = kneewalk::study::animation::defaults(Subject::Gait);
//   cfg.seconds = 4;                 // (the telescopic subject: cfg.telescopic, as the front end read it)
//   const auto result = kneewalk::study::animation::run(cfg);
//   kneewalk::io::write_dataset("gait.csv", to_dataset(result), sidecar(result));
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/dfc.hpp"
#include "geometry/pose.hpp"
#include "io/dataset.hpp"
#include "model/kneed_biped.hpp"
#include "sim/walker.hpp"
#include "study/field_error.hpp"
#include "study/pendulum.hpp"
#include "study/telescopic.hpp"

namespace kneewalk::study::animation {

enum class Subject {
  Gait,        // the kneed biped walking (by default its paper gait)
  Pendulum,    // Section 4's double pendulum: the swing leg hanging from a fixed hip
  Telescopic,  // the telescopic-leg biped of Fig. 3, walking its gait of Fig. 4
};
const char* to_string(Subject s);  // "gait", "pendulum", "telescopic"

// Frames a video may hold: 100 minutes at 60 fps. Refused before any work.
inline constexpr double kMaxFrames = 360000;

// The defaults a front end shows before it has a config, and the spec it reads the telescopic
// subject's config from unless told another (figures/telescopic_config.hpp).
inline constexpr double kDefaultFps = 60.0, kDefaultSeconds = 10.0;
inline constexpr const char* kTelescopicSpec = "paper/specs/fig04.toml";

struct AnimationConfig {
  Subject subject = Subject::Gait;
  sim::WalkerInputs model;   // the kneed biped's parameters (gait, pendulum)
  double fps = kDefaultFps;  // frames per second: samples are taken at t = k / fps
  // steps > 0: exactly that many whole steps (gait, telescopic), the last frame at or before the
  // last heel strike; otherwise round(seconds * fps) frames, as many steps as that takes (a walk
  // that fails only after the last frame is no failure).
  int steps = 0;
  double seconds = kDefaultSeconds;
  std::optional<Vec3> init;  // post-impact start (θ1, θ̇1, θ̇2); default: the subject's gait
  // The telescopic biped and Newton's guess for its gait (Fig. 4's); its source is recorded.
  telescopic::Config telescopic;
  double pendulum_theta0 = pendulum::Config{}.theta0;  // [rad] at rest with θ2 = θ3 = this
  double pendulum_lift = 0.05;                         // [m] the pendulum's pivot above the leg length, to swing clear
  // The gait under delayed feedback control of A_m (analysis/dfc.hpp); the gait subject only.
  std::optional<analysis::dfc::Control> control;
};

// The defaults for a subject. The pendulum keeps Section 4 / Fig. 6's reference
// (paper/specs/fig06.toml): T_set = 1 s, δ = 0.
AnimationConfig defaults(Subject subject);

// A frame count a video cannot hold. It names two fields, `field` (seconds or steps) and fps:
// what() is "<field> <value> at fps <fps> <consequence>", and a front end words both in its own
// terms (the command line: "--seconds 10 at --fps 1e-09 gives 0 frames; ...").
struct FrameLimitError : FieldError {
  FrameLimitError(std::string field_name, std::string field_value, std::string fps_value, std::string what_follows)
      : FieldError(std::move(field_name), field_value + " at fps " + fps_value + " " + what_follows),
        value(std::move(field_value)),
        fps(std::move(fps_value)),
        consequence(std::move(what_follows)) {}
  std::string value, fps, consequence;
};

// round(seconds * fps) for a --seconds config; throws FrameLimitError for seconds unless it is 1
// to kMaxFrames. For a steps config, the worst case (every step lasting the walker's time limit)
// must be within kMaxFrames (FrameLimitError for steps).
int frame_count(const AnimationConfig& cfg);
void check_steps(const AnimationConfig& cfg);

struct AnimationResult {
  AnimationConfig config;               // what was run
  std::vector<AnimationSample> frames;  // frames[k] at frames[0].pose.t + k / fps
  TraceLabels labels;                   // what `actuated` and `effort` are, with units
  Vec3 init = Vec3::Zero();             // where the walk started (gait, telescopic)
};

// Throws FieldError for a config that asks for the impossible (fps not positive, steps of the
// pendulum, a control of another subject than the gait, too many frames), std::runtime_error
// when the walk fails before the frames are there ("the walk ended at step N (t = ... s):
// <outcome>") or the telescopic gait is not found.
AnimationResult run(const AnimationConfig& cfg);

// The frames as rows (io/pose_table's animation columns) and the sidecar: subject, fps, trace
// labels and what made them.
io::Dataset to_dataset(const AnimationResult& result);
nlohmann::json sidecar(const AnimationResult& result);

}  // namespace kneewalk::study::animation
