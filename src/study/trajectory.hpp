#pragma once
// The trajectory study (`kneewalk simulate`, Python's simulate()): a walk from a post-impact
// state sampled at a fixed rate at exact times on the dense output, with the kinematics a reader
// plots (knee angle, hip path, clearance), as a dataset with its sidecar.
#include <cstdint>
#include <functional>
#include <span>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/dfc.hpp"
#include "sim/walker.hpp"

namespace kneewalk::study::trajectory {

struct Config {
  sim::WalkerInputs model;
  int steps = 10;
  double rate = 100.0;       // samples per second
  std::optional<Vec3> init;  // post-impact (θ1, θ̇1, θ̇2); default: the paper's fixed point
  // Rough ground: σ > 0 lands step k at h_k ~ N(0, σ²) above its stance level, the
  // heights of walk 0 of `seed` (analysis::terrain_heights); hip_z is then measured from the
  // first stance level.
  double terrain_sigma = 0.0;  // [m]
  std::uint64_t seed = 1;
  // Delayed feedback control of A_m (analysis/dfc.hpp); none: the walker's own reference.
  std::optional<analysis::dfc::Control> control;
};

// Rows a trajectory may hold (about 2.5 GB of CSV): the front ends refuse more before any work.
inline constexpr double kMaxRows = 1e7;
// The most rows the configuration can give: every step may last up to the walker's time limit.
double worst_rows(const Config& c);

// The columns of a sample row, in order (step and phase are whole numbers).
inline const std::vector<std::string> kColumns{
    "t",       "step",   "phase",  "theta1",    "theta2",     "theta3", "dtheta1", "dtheta2",
    "dtheta3", "energy", "torque", "clearance", "knee_angle", "hip_x",  "hip_z",   "hip_swing_com"};

// A step failed: what() is "the walk ended at step N: <outcome>".
struct WalkEnded : std::runtime_error {
  WalkEnded(const std::string& what, sim::Outcome o) : std::runtime_error(what), outcome(o) {}
  sim::Outcome outcome;
};

// Walks, handing each sample's row (kColumns' values) to `row` as it comes, so a long walk is
// never held whole. Throws WalkEnded when a step fails.
using RowFn = std::function<void(std::span<const double>)>;
void run(const Config& c, const RowFn& row);

// run() into a dataset file and its sidecar, both written only when the walk completes: the
// study streams its rows (a walk may hold 10^7), so it has no Result to hold and hand back.
void write(const Config& c, const std::string& csv_path);
// The model, reference, scuffing, steps, rate, start, and any rough ground or control.
nlohmann::json sidecar(const Config& c);

}  // namespace kneewalk::study::trajectory
