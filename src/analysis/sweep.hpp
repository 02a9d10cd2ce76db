#pragma once
// Parameter studies of Sections 6.1–6.2 (Figs. 12–14): the gait along A_m, δ or a2 for several
// foot radii, computed two ways at every value:
//  - continuation: a long walk from the previous value's steady state until it settles on a
//    periodic orbit; its last period's steps are the branch values (period doubling → two
//    steady values at one parameter value);
//  - the period-1 fixed point (Newton, continued from the previous value's fixed point) with
//    its Floquet multipliers, so that period doubling is located where a real multiplier
//    crosses −1.
// Continuation starts at the grid value nearest the base model's value of the parameter (the
// nominal A_m = 1.2, δ = 0.2, a2 = 0.4 by default) and runs outward in both directions: two
// independent segments per radius, run in parallel. Results do not depend on the thread count.
#include <array>
#include <complex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/dfc.hpp"
#include "analysis/gait.hpp"
#include "analysis/progress.hpp"

namespace kneewalk::analysis {

enum class SweepParam { Am, Delta, A2 };
std::string_view to_string(SweepParam p);
// "Am", "delta", "a2"; nullopt otherwise.
std::optional<SweepParam> parse_sweep_param(std::string_view name);

// The parameter's value in a model, and the model with the parameter set (a2 follows the
// Section 6.1 family: a2 + a3 = l, r2 = a2/2, r3 = a3/2, stance leg derived from the segments).
double param_value(SweepParam p, const BipedParams& b, const ReferenceParams& r);
void set_param(SweepParam p, double v, BipedParams& b, ReferenceParams& r);

// from, from + step, ..., up to `to` (inclusive within step/1000). Throws std::invalid_argument
// for a non-positive or non-finite step, or to < from.
std::vector<double> sweep_grid(double from, double to, double step);

struct ContinuationOptions {
  sim::Scuffing scuffing = sim::Scuffing::EndsStep;  // Fig. 12: ends a step; Figs. 13–14: ignored
  int max_steps = 3000;                              // per value: steps walked before giving up on settling
  int max_period = 8;                                // longest periodic orbit recognised
  double settle_tolerance = 1e-8;                    // |x_n − x_{n−p}|∞ over a whole period on the section
  double settle_to_fixed_point = 1e-6;               // or |x_n − x*|∞ to a stable period-1 fixed point x*
  double branch_separation = 1e-5;                   // orbit points closer than this (∞-norm) are one branch
  bool fixed_points = true;                          // also the period-1 fixed point and its multipliers
  int max_failures = 3;                              // a segment stops after this many non-convergent values in a row
  // Delayed feedback control of A_m (analysis/dfc.hpp) on every walk, each started with
  // x_{−1} = x_0; the multipliers are then the controlled map's (six, largest first).
  std::optional<dfc::Control> control;
};

// One steady step of a settled orbit.
struct BranchPoint {
  Vec3 state;  // post-impact section state at the start of the step
  GaitDescriptors gait;
};

struct SweepValue {
  double R = 0.0;
  double value = 0.0;
  // Continuation: Walked when the walk settled on a periodic orbit; Unsettled shows as
  // settled = false with outcome Walked; otherwise the outcome of the step that failed.
  sim::Outcome outcome = sim::Outcome::Walked;
  bool settled = false;
  int steps = 0;  // steps walked
  // One per distinct step of the settled orbit, sorted by T (for an unsettled walk: its last
  // max_period steps).
  std::vector<BranchPoint> branches;
  // Orbit averages over one period (eq. 14 over the whole orbit).
  double mean_period = 0.0, mean_speed = 0.0, mean_specific_resistance = 0.0;
  // Period-1 fixed point.
  bool fp_converged = false;
  Vec3 fp_state = Vec3::Zero();
  GaitDescriptors fp_gait;
  std::vector<std::complex<double>> multipliers;  // largest |·| first
  Vec3 end_state = Vec3::Zero();                  // section state where the walk stopped
  bool computed = false;                          // false: the segment had stopped before this value
  bool convergent() const { return computed && outcome == sim::Outcome::Walked && settled; }
  // "walked" (settled), "unsettled" (walked max_steps without settling), "not-computed", or
  // the failing outcome ("settling-time-violated", "fell", "scuffed", ...).
  std::string status() const;
  int period() const { return static_cast<int>(branches.size()); }
};

// One value by continuation from `start` (a section state), with the period-1 fixed point
// searched from `fp_guess` (or from the settled state when absent or when it fails).
SweepValue sweep_value(const BipedParams& b, const ReferenceParams& r, const Vec3& start,
                       const std::optional<Vec3>& fp_guess, const ContinuationOptions& opt);

// A settled starting state for a model: walks from the paper's fixed point and settles.
std::optional<Vec3> initial_state(const BipedParams& b, const ReferenceParams& r, const ContinuationOptions& opt);

// The foot radii of Section 6's studies (Figs. 12–14), the default of every study run per
// radius. An array, so that it is initialised before any static Config that copies it.
inline constexpr std::array<double, 3> kPaperRadii{0.45, 0.50, 0.55};

struct SweepSpec {
  SweepParam param = SweepParam::Am;
  double from = 1.0, to = 1.5, step = 0.01;
  std::vector<double> radii{kPaperRadii.begin(), kPaperRadii.end()};
  BipedParams base;  // R replaced per radius; the swept parameter replaced per value
  ReferenceParams ref;
  ContinuationOptions continuation;
  int threads = 0;  // 0: KNEEWALK_THREADS or all cores
};

// Summary of one radius.
struct RangeEnd {
  bool found = false;      // false: the whole grid converged on this side
  double last = 0.0;       // last convergent value
  double first_bad = 0.0;  // first value beyond it that did not converge
  std::string why;         // its outcome ("settling-time-violated", "scuffed", "unsettled", ...)
};
struct RadiusSummary {
  double R = 0.0;
  bool any = false;  // some value converged
  // The run of walking values around the start; last = its extreme convergent value.
  RangeEnd lower, upper;
  double optimum = 0.0;  // value of least orbit-mean μ in the range
  double optimum_mu = 0.0;
  // Where a real multiplier of the period-1 fixed point crosses −1 (interpolated linearly
  // between grid values), in increasing order: period doublings and their reversals.
  std::vector<double> period_doublings;
  std::optional<double> first_period2;  // first grid value whose continuation settles with period ≥ 2
};

struct SweepResult {
  SweepSpec spec;
  std::vector<double> grid;
  std::size_t start_index = 0;
  std::vector<std::vector<SweepValue>> values;  // [radius][grid index]
  std::vector<RadiusSummary> summary;           // [radius]
};

// `progress` (optional) is called once per (radius, value) walked: radii.size() × grid size.
SweepResult run_sweep(const SweepSpec& spec, const ProgressFn& progress = {});

// Summary of one radius's values (on the grid); used by run_sweep.
RadiusSummary summarize(double R, const std::vector<double>& grid, std::size_t start_index,
                        const std::vector<SweepValue>& values);

// Value between a and b (a < b or a > b) where the multiplier crosses −1, by linear
// interpolation of the most negative real multiplier; nullopt when not bracketed.
std::optional<double> crossing_minus_one(double a, const std::vector<std::complex<double>>& ma, double b,
                                         const std::vector<std::complex<double>>& mb);

}  // namespace kneewalk::analysis
