#pragma once
// The mean first-passage time on i.i.d. normal terrain (`kneewalk mfpt`, `kneewalk mfpt-merge`,
// kneewalk-mpi-mfpt, Python's mfpt() and mfpt_markov(), paper/extra/mfpt.toml): by Monte Carlo,
// sharded like the basin (walk i of a run always draws the same heights, so shards merge back
// into the run byte for byte); its sweep over σ and the foot radius beside the Markov chain's
// estimate; the chain's mesh refinement; and efficiency against robustness, the MFPT of the
// gait of least specific resistance beside the nominal gait's.
//
//   kneewalk::study::mfpt::Config c;
//   c.sigma = 0.002;
//   const auto r = kneewalk::study::mfpt::run(c);
//   kneewalk::io::write_dataset("mfpt.csv", to_dataset(r), sidecar(r));
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/basin.hpp"
#include "analysis/sweep.hpp"
#include "analysis/terrain.hpp"
#include "io/dataset.hpp"
#include "model/params.hpp"
#include "sim/walker.hpp"
#include "study/progress.hpp"

namespace kneewalk::study::mfpt {

// --- one run (or one shard of it) ------------------------------------------------------------
struct Config {
  sim::WalkerInputs model;
  double sigma = 0.01;  // [m]
  int walks = 10000;
  int cap = 2000;  // steps: a walk still standing then is censored
  std::uint64_t seed = 1;
  analysis::Shard shard;  // {0, 1}: every walk
  int threads = 0;
};
struct Result {
  Config config;
  Vec3 fixed_point = Vec3::Zero();               // the gait every walk starts from
  std::vector<std::size_t> walk;                 // the shard's walk indices, in walk order
  std::vector<analysis::FirstPassage> passages;  // passages[k]: walk walk[k]
  analysis::MfptEstimate estimate;               // of the shard's walks
};
// Throws FieldError for σ <= 0 (sigma) or when the walks' records would pass a few GB (walks), std::runtime_error when there is no stable gait. One "mfpt" phase: a unit per walk.
Result run(const Config& c, const Progress& progress = {});
// The whole run (c.shard ignored) from all its walks in walk order, as run returns it for
// shard {0, 1}: for drivers that gather the walks themselves (kneewalk-mpi-mfpt).
Result whole(const Config& c, const std::vector<analysis::FirstPassage>& walks);
// One row per walk, in walk order: walk,steps,fell.
io::Dataset to_dataset(const Result& r);
// The config, the gait, the estimate rule, and the shard (of a shard) or the estimate (of a
// whole run).
nlohmann::json sidecar(const Result& r);
// walks, falls, capped, steps, mfpt, lo, hi (null when infinite).
nlohmann::json estimate_json(const analysis::MfptEstimate& e);

// --- shards back into their run --------------------------------------------------------------
// The run is known only through its parts' records, which must agree: the record is carried
// through as the parts hold it, so that the merged sidecar is the single process's, byte for byte.
struct Merged {
  nlohmann::json run;                            // the parts' shared sidecar, less the shard and the provenance
  std::vector<analysis::FirstPassage> passages;  // walk i at i
  analysis::MfptEstimate estimate;
};
// Throws std::runtime_error naming the file when parts are missing, repeated, malformed or from
// different runs.
Merged merge(const std::vector<std::string>& part_paths);
io::Dataset to_dataset(const Merged& m);  // as to_dataset(run) of the whole run
nlohmann::json sidecar(const Merged& m);  // as sidecar(run) of the whole run

// --- MFPT versus σ for several radii ---------------------------------------------------------
struct SweepConfig {
  sim::WalkerInputs model;
  std::vector<double> radii{analysis::kPaperRadii.begin(), analysis::kPaperRadii.end()};
  std::vector<double> sigmas;
  int walks = 1000;
  int cap = 2000;
  std::uint64_t seed = 1;
  analysis::MarkovOptions markov;
  bool with_markov = true;  // false: the Markov columns are nan (Monte Carlo only)
  int threads = 0;
};
struct SweepPoint {
  double R = 0.0, sigma = 0.0;
  analysis::MfptEstimate estimate;  // Monte Carlo
  analysis::MarkovResult markov;    // nan without the chain
  bool markov_within_ci = false;    // the chain's estimate from the gait in the Monte Carlo interval
};
struct Sweep {
  SweepConfig config;
  std::vector<SweepPoint> points;         // radius by radius, σ by σ
  int compared = 0;                       // points with the chain and at least 10 falls
  int markov_within_ci = 0;               // of those
  bool mfpt_decreases_with_sigma = true;  // at every radius
};
// Throws std::runtime_error when a radius has no stable gait. One "mfpt" phase per point.
Sweep run(const SweepConfig& c, const Progress& progress = {});
// One row per (R, σ): R,sigma,walks,falls,capped,mfpt,lo,hi,lambda2,markov_mfpt,markov_from_gait
io::Dataset to_dataset(const Sweep& s);
// What the claims read: per point the two estimates and whether the chain's lies in the Monte
// Carlo interval, and whether the MFPT falls with σ at every radius.
nlohmann::json summary(const Sweep& s);
// The model, the grid, the walks and the chain's mesh, with the summary.
nlohmann::json sidecar(const Sweep& s);

// --- the Markov chain's mesh refinement at one (gait, σ) -------------------------------------
struct ConvergenceConfig {
  sim::WalkerInputs model;
  double sigma = 0.002;  // [m]
  std::vector<int> res;  // the mesh sizes, each on `markov`'s other options
  analysis::MarkovOptions markov;
};
struct ConvergenceRow {
  int res = 0;
  analysis::MarkovResult markov;
};
struct Convergence {
  ConvergenceConfig config;
  std::vector<ConvergenceRow> rows;
};
// Throws std::runtime_error when there is no stable gait.
Convergence run(const ConvergenceConfig& c, const Progress& progress = {});
// {R, sigma, rows: per mesh {res, dims, states, from_gait, qsd = 1/(1 − λ2), lambda2}}: no
// wall-clock time, so that two runs write the same bytes (the stage's own timing file has it).
nlohmann::json sidecar(const Convergence& c);

// --- efficiency against robustness ----------------------------------------------------------
// The gait of least specific resistance (the gait optimiser: eq. (4) from the model's reference,
// its default limits, scuffing ending a step) beside the model's own gait, each walked over σ at
// the model's R by Monte Carlo.
struct TradeoffConfig {
  SweepConfig sweep;           // the σ sweep it sits beside: its model, walks, cap, seed, threads
  std::vector<double> sigmas;  // [m]
  int optimum_starts = 1;      // the optimiser's seeded starts
};
struct TradeoffGait {
  std::string name;  // "nominal", "optimal"
  ReferenceParams ref;
  double mu = 0.0;  // its specific resistance
  Sweep sweep;      // one radius, no chain
};
struct Tradeoff {
  TradeoffConfig config;
  std::vector<TradeoffGait> gaits;  // the nominal gait, then the optimal one
  // The least-μ gait's MFPT below the nominal one's at every σ: the upper end of its 95 %
  // interval below the nominal's lower end.
  bool least_mu_falls_sooner = false;
};
// Throws std::runtime_error when the optimiser finds no feasible gait or a gait is not stable.
// An "mfpt" phase per (gait, σ); the optimiser draws none.
Tradeoff tradeoff(const TradeoffConfig& c, const Progress& progress = {});
// One row per (gait, σ): gait,Am,Tset,delta,mu,sigma,walks,falls,capped,mfpt,lo,hi
io::Dataset to_dataset(const Tradeoff& t);
// The settings of the σ sweep beside it (its model, grid, walks and chain), the trade-off's R,
// σ, gaits (each with its summary) and optimiser.
nlohmann::json sidecar(const Tradeoff& t);
// What the σ sweep's sidecar carries of it: "tradeoff" (the gaits with their summaries) and
// "tradeoff_summary" {least_mu_falls_sooner}.
nlohmann::json summary(const Tradeoff& t);

}  // namespace kneewalk::study::mfpt
