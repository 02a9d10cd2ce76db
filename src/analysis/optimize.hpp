#pragma once
// Gait optimisation: the eq. (4) reference (A_m, T_set, δ) whose period-1 gait has the
// least specific resistance μ, subject to stability, the settling time, mid-swing clearance and
// the knee torque. NLopt's SLSQP works on exact sensitivities (gait_sensitivities) for μ, T, V̄
// and clearance, forward differences of the fixed point for the multipliers and the torque;
// COBYLA, derivative-free, cross-checks it from the same starts.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/gait.hpp"
#include "sim/walker.hpp"

namespace kneewalk::analysis {

struct GaitLimits {
  double max_multiplier = 0.95;     // largest |multiplier| of the Poincaré map
  double settle_margin = 0.02;      // T ≥ T_set + margin [s]
  double min_clearance = 0.005;     // mid-swing clearance [m] (a scuffing step is no gait)
  double max_torque = 10.0;         // peak |u_K| while the knee is driven, t ≤ T_set [N m]
  std::optional<double> min_speed;  // V̄ ≥ min_speed [m/s]
  double min_bending = 0.2;         // T_set − δ ≥ min_bending [s]: the flexion is not a jerk
};

// Peak |u_K| over the driven phase t ∈ [0, T_set] of the step from the section state `s`,
// sampled every `dt` on the dense output (after T_set u_K only holds the lock).
double peak_knee_torque(const sim::Walker& w, const Vec3& s, double dt = 1e-3);

// A gait with the figures the limits are stated in.
struct GaitPoint {
  ReferenceParams ref;
  GaitFixedPoint gait;
  GaitDescriptors descriptors;
  double multiplier = 0.0;  // largest |multiplier|
  double torque = 0.0;      // peak_knee_torque
};
// nullopt when Newton from `guess` (then after `settle` steps) finds no gait.
std::optional<GaitPoint> gait_point(const sim::WalkerInputs& model, const Vec3& guess, int settle);

// The reference families: eq. (4) in (A_m, T_set, δ), its components not free keeping their
// values in the start; or the Bézier flexion of model/kneed_biped.hpp in (T_set, c_1..c_m).
enum class Family { Eq4, Bezier };
constexpr const char* to_string(Family f) { return f == Family::Eq4 ? "eq4" : "spline"; }

struct Problem {
  sim::WalkerInputs model;  // the robot, the start reference (Bezier: ref.shape set), scuffing
  Family family = Family::Eq4;
  std::array<bool, 3> free{true, true, true};                        // Eq4: A_m, T_set, δ
  std::array<double, 3> lower{0.6, 0.5, 0.0}, upper{1.6, 1.2, 0.5};  // A_m, T_set, δ
  double shape_lower = 0.0, shape_upper = 2.5;                       // Bézier ordinates [rad]: the knee only flexes
  GaitLimits limits;
};

enum class Solver { Slsqp, Cobyla };
constexpr const char* to_string(Solver s) { return s == Solver::Slsqp ? "SLSQP" : "COBYLA"; }

struct OptimizeOptions {
  double xtol_rel = 1e-6;  // both solvers stop when a step changes every parameter less
  int max_evaluations = 400;
  double fd_step = 1e-5;      // forward-difference step of the multiplier and torque gradients
  double cobyla_step = 0.02;  // COBYLA's initial trust radius, each parameter
};

// Constraint values c ≤ 0 at a gait, in this order (units: 1, s, relative, relative, relative, s);
// the bending time is eq. (4)'s (−1 for a Bézier reference).
constexpr std::array<const char*, 6> kConstraintNames{"multiplier", "settling_margin", "clearance",
                                                      "torque",     "min_speed",       "bending_time"};
std::array<double, 6> constraint_values(const GaitPoint& g, const GaitLimits& lim);

struct Optimum {
  Solver solver = Solver::Slsqp;
  ReferenceParams start;
  std::optional<GaitPoint> best;  // the optimum (absent when no gait was ever found)
  double max_violation = 0.0;     // largest constraint value at the optimum (≤ tolerance: feasible)
  int evaluations = 0;            // gaits located, the difference quotients included
  int result = 0;                 // nlopt_result
};

// One local run from the gait `start_gait` (its reference is the start). `on_evaluation` is
// called once per objective evaluation with μ there (from this thread). Deterministic: every
// Newton is warm-started from the nearest fixed point this run has found. Gradients: μ, T, V̄
// and clearance exact for Eq4 (gait_sensitivities), everything else by forward differences.
Optimum optimize(const Problem& p, Solver solver, const GaitPoint& start_gait, const OptimizeOptions& opt,
                 const std::function<void(double)>& on_evaluation = {});

// Bézier ordinates (m of them) shaped like eq. (4) with `ref` and with its peak (found on
// `samples` + 1 points of [0, T_set]): the spline family's start beside the paper's reference.
std::vector<double> fit_shape(const ReferenceParams& ref, int m, int samples = 200);

// Walks `steps` steps from the gait's fixed point with the walker's own (recording) tolerances,
// independently of Newton, and measures every limit on every step; the multiplier is estimated
// from the decay of a 1e-4 perturbation over the second half of a second walk.
struct Verification {
  int steps = 0;                     // walked
  double min_settling_margin = 0.0;  // min over steps of T − T_set [s]
  double min_clearance = 0.0;        // min mid-swing clearance [m]
  double max_torque = 0.0;           // max driven-phase peak |u_K| [N m]
  double min_speed = 0.0;            // min step speed [m/s]
  double drift = 0.0;                // max |x_k − x*| over the steps
  double multiplier_estimate = 0.0;
  bool holds = false;  // every limit held on every step
};
Verification verify_gait(const sim::WalkerInputs& model, const GaitPoint& g, const GaitLimits& lim, int steps = 100);

}  // namespace kneewalk::analysis
