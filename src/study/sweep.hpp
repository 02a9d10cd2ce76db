#pragma once
// The parameter study of Section 6 (Figs. 12–14, `kneewalk sweep`, Python's sweep()): the
// continuation of analysis/sweep.hpp along A_m, δ or a2 for several foot radii, its dataset
// (one row per branch point of every value) and its sidecar, set up once for every front end;
// the trends the text reads off a study, and the study's range ends under each reading of
// Section 6.1's unprinted choices.
#include <cstddef>
#include <optional>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/sweep.hpp"
#include "geometry/interval.hpp"
#include "io/dataset.hpp"
#include "study/progress.hpp"

namespace kneewalk::study::sweep {

struct Config {
  analysis::SweepParam param = analysis::SweepParam::Am;
  double from = 1.0, to = 1.5, step = 0.01;                                               // the swept values
  std::vector<double> radii{analysis::kPaperRadii.begin(), analysis::kPaperRadii.end()};  // [m]
  BipedParams base;                            // Table I; R replaced per radius, the swept parameter per value
  ReferenceParams ref;                         // the Section 6 reference
  analysis::ContinuationOptions continuation;  // scuffing ending a step, steps per value, Newton
  int threads = 0;                             // 0: KNEEWALK_THREADS or all cores
};

struct Result {
  Config config;
  std::vector<double> grid;                               // the swept values
  std::size_t start_index = 0;                            // where each continuation starts
  std::vector<std::vector<analysis::SweepValue>> values;  // [radius][grid index]
  std::vector<analysis::RadiusSummary> summary;           // [radius]
};

// One progress phase, "sweep <param>", of one unit per (radius, value).
Result run(const Config& c, const Progress& progress = {});

// Rows: one per branch point of every value (one row with empty gait columns for values that did
// not converge). Columns: R, <param>, branch, period, T, V, mu, clearance, min_clearance,
// scuffed, orbit_T, orbit_V, orbit_mu, steps, outcome, fp_T, fp_V, fp_mu, fp_clearance,
// mult1_re, mult1_im, mult2_re, mult2_im, mult3_re, mult3_im, mult_max_abs.
io::Dataset to_dataset(const Result& r);
// The study, its grid and radii, the model, reference, scuffing rule, continuation settings and
// "summary": per radius the convergent range, its ends and why they end, the least-μ value and
// the flips.
nlohmann::json sidecar(const Result& r);

// --- the trends of Sections 6.1–6.2 ----------------------------------------------------------
// T and V̄ grow with A_m and δ, μ falls then rises, the clearance falls as a2 grows; a larger
// foot walks faster with lower μ and clears less. Each trend is measured pair by pair along the
// grid, over the paper's own range only, on the orbit means of convergent walking (a period-2
// gait by the mean of its two steps). The step period and speed are also read on the period-1
// fixed point (stable or not), the other plain reading once the gait has bifurcated.
struct TrendsConfig {
  std::optional<double> from, to;  // the paper's range (a grid may go past it); none: the grid's end
};
// Does a value grow (or fall) strictly between successive counted values of one radius?
struct Monotone {
  bool holds = false;
  int pairs = 0, broken_pairs = 0;
  std::optional<double> holds_until;  // the last value before the first pair that breaks it
};
// μ strictly down to its least value, strictly up after it, the least not at an end.
struct Valley {
  bool read = false;  // false: fewer than three convergent values, nothing else is read
  bool holds = false;
  int broken_pairs = 0;
  double least_at = 0.0;
};
// At every value where two successive radii both converge: does the larger foot's value lie
// on the trend's side of the smaller's?
struct FootComparison {
  bool holds = false;
  int compared = 0, broken = 0;
};
struct RadiusTrends {
  double R = 0.0;
  // a2: clearance_falls (the branches' mean clearance); A_m and δ: the others.
  Monotone clearance_falls, T_grows, V_grows, period1_T_grows, period1_V_grows;
  Valley mu_falls_then_rises;
  std::optional<double> first_scuffing;  // the least value where convergent walking scuffs
};
struct Trends {
  analysis::SweepParam param = analysis::SweepParam::Am;
  Interval range;                        // the stretch of the grid read
  std::vector<RadiusTrends> per_radius;  // [radius]
  // a2: lower_clearance; A_m and δ: faster and lower_mu.
  FootComparison faster, lower_mu, lower_clearance;
};
Trends trends(const TrendsConfig& c, const Result& r);
// "trends" (from, to, per_radius, larger_foot and "readings": the report's table of where each
// trend holds up to) and "first_scuffing" (per radius, null where walking never scuffs).
nlohmann::json sidecar(const Trends& t);

// --- the range ends under each reading of Section 6.1 ----------------------------------------
// Section 6.1 keeps Table I "except a2, a3, r2, r3" without saying whether the stance leg
// follows the segments, and Fig. 12's scuffing rule is not printed.
enum class Stance { Derived, KeptAtTable1 };
struct ReadingsConfig {
  std::vector<Stance> stances;
  std::vector<sim::Scuffing> scuffings;
};
struct RangeReading {
  Stance stance = Stance::Derived;
  sim::Scuffing scuffing = sim::Scuffing::EndsStep;
  analysis::RadiusSummary summary;  // of one radius
};
// The study `main` under every (stance, scuffing) pair, stance by stance, per radius; `main`
// itself where the pair is its own reading, otherwise a run of its config so changed.
std::vector<RangeReading> readings(const ReadingsConfig& c, const Result& main, const Progress& progress = {});
// One row per reading and radius: stance, scuffing, R, lower, upper (the range ends as the
// report prints them) and the first period doubling (null when none).
nlohmann::json sidecar(const std::vector<RangeReading>& all);

}  // namespace kneewalk::study::sweep
