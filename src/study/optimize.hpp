#pragma once
// The gait-optimisation study (`kneewalk optimize`, the extras optimize_*): the knee reference
// (eq. 4, or the Bézier flexion) of least specific resistance under the limits of analysis::GaitLimits, from seeded starts by
// SLSQP and COBYLA in parallel, each optimum walked 100 steps to check its limits, and
// optionally the Pareto front of μ against a least speed V̄; and eq. (4)'s family beside the
// Bézier one (paper/extra/optimize.toml): their optima against the paper's gait, and the better
// one walked.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/optimize.hpp"
#include "io/dataset.hpp"
#include "sim/walker.hpp"
#include "study/progress.hpp"

namespace kneewalk::study::optimize {

struct Config {
  sim::WalkerInputs model;  // Table I, the paper's reference (start 0), scuffing ending a step
  analysis::Family family = analysis::Family::Eq4;
  std::array<bool, 3> free{true, true, true};  // Eq4: A_m, T_set, δ; fixed ones keep model.ref's
  std::array<double, 3> lower{0.6, 0.5, 0.0}, upper{1.6, 1.2, 0.5};
  int shape_size = 5;                           // Bezier: free ordinates c_1..c_m
  double shape_lower = 0.0, shape_upper = 2.5;  // [rad]
  analysis::GaitLimits limits;
  analysis::OptimizeOptions options;
  int starts = 4;  // start 0 is model.ref; the others seeded in the start box
  unsigned long seed = 1;
  std::array<double, 3> start_lower{1.0, 0.7, 0.12}, start_upper{1.4, 0.9, 0.3};
  std::vector<double> pareto_speeds;  // least speeds V̄ of the front [m/s]; empty: no front
  int verify_steps = 100;
  int threads = 0;
};

struct Run {
  analysis::Solver solver;
  int start = 0;
  analysis::Optimum optimum;
};

struct Best {
  int run = -1;  // index into runs; -1: no feasible optimum
  analysis::Verification verification;
};

struct ParetoPoint {
  double min_speed = 0.0;
  analysis::Optimum optimum;
  analysis::Verification verification;
};

struct Result {
  Config config;
  analysis::GaitPoint paper;  // the gait of model.ref
  std::vector<ReferenceParams> starts;
  std::vector<Run> runs;  // start-major, SLSQP then COBYLA
  Best slsqp, cobyla;     // the least feasible μ of each solver
  std::vector<ParetoPoint> pareto;
  double seconds = 0.0;
};

// Throws FieldError ("starts") for a start count < 1, std::runtime_error when the paper's
// reference has no gait. One progress phase, "optimize", of the solvers' budget (starts × 2 ×
// max_evaluations), one unit per objective evaluation: they mostly converge long before it, and
// the Pareto front's evaluations come on top.
Result run(const Config& c, const Progress& progress = {});

// SLSQP's best, COBYLA's where SLSQP found no feasible optimum.
const Best& chosen(const Result& r);
// The chosen best's gait; nullptr when neither solver found a feasible one.
const analysis::GaitPoint* optimum(const Result& r);

// The seeded starts: start 0 is model.ref, the others uniform in the start box (free components);
// for the Bezier family each is replaced by its least-squares Bézier fit (fit_shape), δ = 0.
std::vector<ReferenceParams> seeded_starts(const Config& c);

// The Pareto front: one row per least speed with an optimum. Columns: min_speed, speed, mu,
// Tset, feasible, limits_hold.
io::Dataset to_pareto_dataset(const Result& r);
// The run (`optimize --json`, Python's optimize().to_dict()): family, bounds, limits, the
// paper's gait, every run, each solver's best with its verification, their agreement, the front.
nlohmann::json sidecar(const Result& r);
// One gait of the study: its reference, fixed point, descriptors, multipliers and constraints.
nlohmann::json to_json(const analysis::GaitPoint& g, const analysis::GaitLimits& lim);

// --- eq. (4)'s family beside the Bézier one --------------------------------------------------
struct ComparisonConfig {
  Config eq4;                  // with its Pareto front; the Bézier study is it with family Bezier and no front
  double profile_t_end = 1.2;  // [s] the flexions drawn over [0, profile_t_end]
  int profile_samples = 601;
  int gait_steps = 4;        // the better optimum walked from its fixed point
  double gait_rate = 500.0;  // [1/s] its samples on the dense output
};
struct Comparison {
  ComparisonConfig config;
  Result eq4, bezier;
  analysis::GaitPoint eq4_optimum, bezier_optimum;
  std::vector<sim::Sample> gait;  // the better optimum's walk
  const analysis::GaitPoint& better() const {
    return bezier_optimum.descriptors.specific_resistance < eq4_optimum.descriptors.specific_resistance ? bezier_optimum
                                                                                                        : eq4_optimum;
  }
};
// Throws std::runtime_error when a family has no feasible optimum or the better one fails to walk.
Comparison compare(const ComparisonConfig& c);
// The model, both studies, the table of the paper's gait and the two optima (μ, its improvement
// on the paper's, V̄, T, multiplier, clearance, peak torque), the improvements, whether the
// limits hold and the spline is at or below eq. (4). Wall-clock time is the stage's timing file's.
nlohmann::json sidecar(const Comparison& c);
// The flexions f(t) on the profile's samples: t, fig9_optimal (Fig. 9's optimum at the nominal
// amplitude), nominal (eq. (4) at the model's reference), eq4 and spline (the two optima).
io::Dataset to_profile_dataset(const Comparison& c);
// Fig. 10's columns: t,step,phase,theta1..3,dtheta1..3,energy,torque,clearance,hip_swing_com,knee_angle.
io::Dataset to_gait_dataset(const Comparison& c);
nlohmann::json gait_sidecar(const Comparison& c);  // the better optimum's reference, the steps
// The eq. (4) study's front (to_pareto_dataset) with its optimum's speed and μ.
nlohmann::json pareto_sidecar(const Comparison& c);

}  // namespace kneewalk::study::optimize
