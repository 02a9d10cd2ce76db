#pragma once
// Delayed feedback control beyond the paper (paper/extra/dfc_*.toml; analysis/dfc.hpp), three
// runs, each Config → run → Result with its dataset and sidecar: the gains that stabilise the
// period-1 gait over a range of A_m (region), the controlled walker against the uncontrolled one
// beyond the flip (compare), and the controlled gait's basin on Fig. 15's slice (b) (basin).
//
//   kneewalk::study::dfc::RegionConfig c;
//   const auto r = kneewalk::study::dfc::run(c);
//   kneewalk::io::write_dataset("region.csv", to_dataset(r), sidecar(r));
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/basin.hpp"
#include "analysis/bifurcation.hpp"
#include "analysis/dfc.hpp"
#include "io/dataset.hpp"
#include "study/basin.hpp"
#include "study/progress.hpp"

namespace kneewalk::study::dfc {

// The (A_m, K) stability region of the period-1 gait.
struct RegionConfig {
  BipedParams base;  // Table I; the spec's [model] sets R
  ReferenceParams ref;
  sim::Scuffing scuffing = sim::Scuffing::Ignored;
  double am_from = 1.0, am_to = 1.6, am_step = 0.01;
  double k_from = -6.0, k_to = 10.0;
  int k_samples = 161;
  analysis::dfc::Control control;  // its state is the region's; its gain the one followed alone
};
struct RegionValue {
  double Am = 0.0;
  bool fp = false;      // the period-1 fixed point was found (every step walked)
  std::string failure;  // otherwise why
  double rho_uncontrolled = 0.0;
  std::vector<double> rho;                      // [K sample]
  std::vector<std::vector<Interval>> by_state;  // stabilising K per state th1, dth1, dth2
  double rho_at_gain = 0.0;                     // the controlled radius at control.gain
};
struct Region {
  RegionConfig config;
  std::vector<double> am_grid, k_grid;
  std::vector<RegionValue> values;
};
// One "dfc region" phase: a unit per A_m.
Region run(const RegionConfig& c, const Progress& progress = {});
io::Dataset to_dataset(const Region& r);  // Am, K, rho, rho_uncontrolled (NaN where no fixed point)
// The config, the grids, per A_m the stabilising gains by state fed back, the summary.
nlohmann::json sidecar(const Region& r);

// The controlled walker against the uncontrolled one at one A_m beyond the flip.
struct CompareConfig {
  BipedParams base;
  ReferenceParams ref;  // A_m beyond the flip
  sim::Scuffing scuffing = sim::Scuffing::Ignored;
  analysis::dfc::Control control;
  int steps = 200;
  double kick = 0.01;  // start: the fixed point displaced by this along every component
};
struct Compare {
  CompareConfig config;
  analysis::GaitFixedPoint gait;  // the uncontrolled (unstable) period-1 gait
  analysis::dfc::ControlledWalk uncontrolled, controlled;
  analysis::FixedPoint<6> controlled_fp;                     // Newton on the augmented map
  std::vector<std::complex<double>> controlled_multipliers;  // from the augmented Jacobian
  std::optional<analysis::bif::PeriodicOrbit> period2;       // the uncontrolled period-2 orbit
  std::vector<analysis::GaitDescriptors> period2_steps;
};
// Throws std::runtime_error when there is no period-1 gait. Two walks, no phase to report.
Compare run(const CompareConfig& c);
// k, dth1_uncontrolled, dth1_controlled, Am_controlled, error_uncontrolled, error_controlled
// (|s_k − s*|∞ to the period-1 fixed point s*).
io::Dataset to_dataset(const Compare& r);
// The config, the period-1 gait with and without the control, the period-2 orbit beside it.
nlohmann::json sidecar(const Compare& r);

// The basin of the controlled gait on Fig. 15's slice (b) (paper/extra/dfc_basin.toml). Three
// panels, each its own basin run through its own fixed point: Fig. 15(b)'s uncontrolled basin
// at the reference A_m, the controlled one at the same A_m, and the controlled one at am_beyond
// (past the flip, where the uncontrolled gait is unstable and has no basin). Each cell is walked
// by the controlled map from (x0, x0).
struct BasinConfig {
  analysis::BasinSetup setup;  // the model at the reference A_m and the membership rules; no control
  analysis::dfc::Control control;
  double am_beyond = 1.35;
  int res = basin::kDefaultSliceRes;  // points per axis of the slice
  int threads = 0;                    // 0: KNEEWALK_THREADS or all cores
};
struct BasinPanel {
  std::string name;  // "uncontrolled", "controlled", "beyond"
  double Am = 0.0;
  bool controlled = false;
  study::basin::Config config;  // the panel's basin run
  study::basin::Result run;
};
struct Basin {
  BasinConfig config;
  std::vector<BasinPanel> panels;  // in that order
};
// One "dfc basin" phase: a unit per panel.
Basin run(const BasinConfig& c, const Progress& progress = {});
// The panels' rows (study::basin::columns()), the grid column naming the panel.
io::Dataset to_dataset(const Basin& b);
// The uncontrolled panel's run (model, rules, integrator), the grids, the control, per-panel
// summaries and the comparison with Fig. 15(b): the controlled basin's size relative to the
// uncontrolled one, and the share of the uncontrolled basin the controlled one keeps.
nlohmann::json sidecar(const Basin& b);

}  // namespace kneewalk::study::dfc
