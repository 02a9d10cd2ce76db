#pragma once
// The bifurcation study beyond the paper (paper/extra/orbit_*.toml): per foot radius,
// the orbit diagram along A_m or δ and the Newton cascade of period 1, 2, 4, ... branches
// (analysis/bifurcation.hpp), its datasets and sidecar, set up once for every front end.
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/bifurcation.hpp"
#include "io/dataset.hpp"
#include "study/progress.hpp"

namespace kneewalk::study::bifurcation {

struct Config {
  analysis::SweepParam param = analysis::SweepParam::Am;
  double from = 1.0, to = 1.6, step = 0.01;
  std::vector<double> radii{analysis::kPaperRadii.begin(), analysis::kPaperRadii.end()};
  BipedParams base;  // R replaced per radius
  ReferenceParams ref;
  sim::Scuffing scuffing = sim::Scuffing::Ignored;  // as Figs. 13–14
  analysis::bif::OrbitOptions orbit;
  analysis::bif::BranchOptions branches;
  bool cascade = true;  // also the Newton branches
  int threads = 0;
};

struct RadiusResult {
  double R = 0.0;
  std::vector<analysis::bif::OrbitValue> orbit;  // [grid index]
  analysis::bif::Cascade cascade;
};

struct Result {
  Config config;
  std::vector<double> grid;
  std::vector<RadiusResult> radii;
};

// Orbit diagrams and cascades of every radius, in parallel (results independent of threads):
// one progress phase, "bifurcation <param>", of two units per radius (its diagram, its cascade).
Result run(const Config& c, const Progress& progress = {});

// The orbit diagrams: one row per recorded section state (a failed value: one row with its
// outcome and NaN state). Columns: R, <param>, n, th1, dth1, dth2, outcome, lyapunov.
io::Dataset to_orbit_dataset(const Result& r);
// The Newton branches: one row per orbit point of every branch value. Columns: R, <param>,
// period, point, th1, dth1, dth2, stable, mult_neg_real (most negative real multiplier of DP^n),
// rho.
io::Dataset to_branch_dataset(const Result& r);
// The grid, model and orbit settings and, per radius, the walk's range ends and why, the flips,
// their interval ratios, the branches' ends and the largest Lyapunov exponent along the diagram.
nlohmann::json sidecar(const Result& r);

}  // namespace kneewalk::study::bifurcation
