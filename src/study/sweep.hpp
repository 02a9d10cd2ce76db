#pragma once
// The parameter study of Section 6 (Figs. 12–14, `kneewalk sweep`, Python's sweep()): the
// continuation of analysis/sweep.hpp, its dataset (one row per branch point of every value) and
// its sidecar, set up once for every front end.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "analysis/sweep.hpp"
#include "io/dataset.hpp"
#include "study/progress.hpp"

namespace kneewalk::study::sweep {

// The study's inputs; analysis::SweepSpec holds the defaults (grid step 0.01, radii 0.45, 0.50,
// 0.55 m, Table I, the Section 6 reference, scuffing ending a step).
using Config = analysis::SweepSpec;
using Result = analysis::SweepResult;

// Walks the study: one progress phase, "sweep <param>", of one unit per (radius, value).
Result run(const Config& c, const Progress& progress = {});

// Rows: one per branch point of every value (one row with empty gait columns for values that did
// not converge). Columns: R, <param>, branch, period, T, V, mu, clearance, min_clearance,
// scuffed, steps, outcome, settled, fp_T, fp_V, fp_mu, fp_clearance, mult1_re, mult1_im,
// mult2_re, mult2_im, mult3_re, mult3_im, mult_max_abs.
io::Dataset to_dataset(const Result& r);
// Per radius: the convergent range, its ends and why they end, the least-μ value, the flips.
nlohmann::json summary_json(const Result& r);
// The sidecar: the study, its grid and radii, the model, reference, scuffing rule, continuation
// settings and the summary.
nlohmann::json meta(const Result& r);

}  // namespace kneewalk::study::sweep
