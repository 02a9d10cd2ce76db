#pragma once
// The parameter study of Section 6 (Figs. 12–14, `kneewalk sweep`, Python's sweep()): the
// continuation of analysis/sweep.hpp along A_m, δ or a2 for several foot radii, its dataset
// (one row per branch point of every value) and its sidecar, set up once for every front end.
#include <cstddef>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/sweep.hpp"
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

}  // namespace kneewalk::study::sweep
