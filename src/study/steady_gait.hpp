#pragma once
// The steady gait of Figs. 10–11, recorded on the dense output after a long transient from a
// start away from the gait, with the facts the figures show measured on the recording (the
// claims in paper/claims.toml read them) and, on request, Section 5.1's two statements about the
// reference: with a long T_set and no delay a heel strike comes before the knee is straight, and
// the delay δ restores more energy than none.
//
//   kneewalk::study::steady_gait::Config c;   // Table I, the Section 5.2 reference
//   c.init = {...};
//   const auto r = kneewalk::study::steady_gait::run(c);
//   kneewalk::io::write_dataset("fig10.csv", time_series(r), sidecar(r));
#include <optional>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/gait.hpp"
#include "io/dataset.hpp"
#include "sim/walker.hpp"

namespace kneewalk::study::steady_gait {

struct Section51Config {
  double Tset = 1.2;  // [s] the long settling time, walked with δ = 0
  int steps = 20;
};
struct Config {
  BipedParams params;                // Table I
  ReferenceParams ref;               // the Section 5.2 reference
  Vec3 init = Vec3::Zero();          // post-impact start (θ1, θ̇1, θ̇2)
  double t_from = 0.0, t_end = 0.0;  // [s] the recorded window
  double rate = 500.0;               // samples per second
  std::optional<Section51Config> section51;
};

struct Section51 {
  int long_Tset_steps_walked = 0;
  sim::Outcome long_Tset_outcome = sim::Outcome::Walked;
  double restored_with_delay = 0.0, restored_without_delay = 0.0;  // [J] over one step from the gait
  sim::Outcome with_delay_outcome = sim::Outcome::Walked, no_delay_outcome = sim::Outcome::Walked;
};
struct Result {
  Config config;
  std::vector<sim::Sample> samples;  // within the window
  std::vector<double> step_periods;  // of the steps that end inside the window
  analysis::GaitFixedPoint gait;     // Newton from the paper's fixed point
  analysis::GaitDescriptors descriptors;
  double min_clearance_knee_bent = 1e9;  // swing foot, while the knee is bent by more than 0.05 rad
  double knee_angle_max = 0.0;
  double energy_rise_while_bending = 1e9;        // the smallest over the bending episodes seen whole
  double energy_change_while_stretching = -1e9;  // the largest
  double knee_gain_max = 0.0;                    // eq. (10)'s denominator −Sᵀ M⁻¹ S, its largest value
  double restored_per_step = 0.0;                // [J] the knee cycle's energy over the steady step
  std::optional<Section51> section51;
};
// Throws std::runtime_error when the walk fails before the window's end.
Result run(const Config& c);
// t,step,phase,theta1..3,dtheta1..3,energy,torque,clearance,hip_swing_com,knee_angle per sample.
io::Dataset time_series(const Result& r);
// The walker's pose per sample (io/pose_table's pose columns).
io::Dataset poses(const Result& r);
// The fixed point with its multipliers and energy balance, the measured facts, the model, the
// start, window and rate, and section51 when asked.
nlohmann::json sidecar(const Result& r);

}  // namespace kneewalk::study::steady_gait
