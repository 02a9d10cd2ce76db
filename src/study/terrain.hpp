#pragma once
// The rough-ground studies (paper/extra/gsn.toml, paper/extra/mfpt.toml): the gait
// sensitivity norm along the A_m and δ families for several foot radii, and the mean
// first-passage time on i.i.d. normal terrain by Monte Carlo (sharded like the basin: walk i of a
// run always draws the same heights) and by a Markov chain.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/basin.hpp"
#include "analysis/sweep.hpp"
#include "analysis/terrain.hpp"
#include "io/dataset.hpp"

namespace kneewalk::study::terrain {

// The gait of a walker, found from the paper's fixed point (Newton, then settling), with its
// linearisation on rough ground; nullopt when there is no gait or it is at the edge of walking.
struct Gait {
  analysis::GaitFixedPoint gait;
  analysis::TerrainLinearisation lin;
  analysis::GaitSensitivityNorm gsn;
};
std::optional<Gait> terrain_gait(const sim::WalkerInputs& in, const Vec3& guess);

// --- gait sensitivity norm ---------------------------------------------------------------
struct GsnConfig {
  sim::WalkerInputs model;         // the base gait (scuffing as the paper's Sections 6.2–6.3)
  std::vector<double> radii{analysis::kPaperRadii.begin(), analysis::kPaperRadii.end()};
  std::vector<double> Am;          // the A_m family (other reference values as `model`)
  std::vector<double> delta;       // the δ family
  int threads = 0;
};
// One row per (radius, family, value), each family followed from its first value by
// continuation (the previous fixed point is the next guess); columns:
//   R,family,value,converged,max_multiplier,step_period,speed,gsn_h,gsn_v,
//   gain_T_h,gain_L_h,gain_v_h,gain_T_v,gain_L_v,gain_v_v
io::Dataset gsn_run(const GsnConfig& c);
nlohmann::json gsn_meta(const GsnConfig& c);

// --- linear versus simulated variances ----------------------------------------------------
// `walks` walks of `steps` steps each on heights N(0, σ²) from the gait (walk i draws the
// heights of terrain walk i of `seed`): the indicators' sample variances (the first 100 steps
// of each walk left out, about the mean of all walks) against the H2 prediction σ² Y_ii and against the same
// heights through the linearisation. `se_predicted`: the standard error of the ratio
// simulated / predicted from the spread of the per-walk ratios (its sampling error).
struct VarianceCheck {
  int walks = 0, steps = 0;
  analysis::Indicators simulated, linear_walk, predicted, se_predicted;
};
VarianceCheck variance_check(const sim::WalkerInputs& in, double sigma, int walks, int steps, std::uint64_t seed,
                             int threads = 0);
// Its record (the claims read the ratios): sigma, walks, steps, seed, the variances, the ratios
// simulated / predicted (with their standard errors) and simulated / same-heights linear walk.
nlohmann::json variance_check_json(const VarianceCheck& v, double sigma, std::uint64_t seed);

// --- mean first-passage time ---------------------------------------------------------------
struct MfptConfig {
  sim::WalkerInputs model;
  double sigma = 0.01;       // [m]
  int walks = 10000;
  int cap = 2000;            // steps: a walk still standing then is censored
  std::uint64_t seed = 1;
  analysis::Shard shard;     // {0, 1}: every walk
  int threads = 0;
};
// One row per walk of the shard, in walk order: walk,steps,fell. Meta: the config, the gait,
// the shard, and (for a whole run) the estimate.
struct MfptRun {
  io::Dataset data;
  nlohmann::json meta;
  analysis::MfptEstimate estimate;  // of the shard's walks
};
MfptRun mfpt_run(const MfptConfig& c, bool quiet = false);
// The whole run (c.shard ignored) from all its walks in walk order, as mfpt_run returns it for
// shard {0, 1}: for drivers that gather the walks themselves (kneewalk-mpi-mfpt).
MfptRun mfpt_whole(const MfptConfig& c, const std::vector<analysis::FirstPassage>& walks);
// Shards of one run back into the run's dataset and meta, byte for byte; throws
// std::runtime_error naming the file when parts are missing, repeated or from different runs.
MfptRun mfpt_merge(const std::vector<std::string>& part_paths);
nlohmann::json estimate_json(const analysis::MfptEstimate& e);

// MFPT versus σ for several radii: Monte Carlo (walks, cap) and the Markov chain, one row per
// (R, σ): R,sigma,walks,falls,capped,mfpt,lo,hi,lambda2,markov_mfpt,markov_from_gait
struct MfptSweepConfig {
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
// The summary the claims read: per row the two estimates and whether the chain's lies in the
// Monte Carlo interval, and whether the MFPT falls with σ at every radius.
struct MfptSweep {
  io::Dataset data;
  nlohmann::json summary;
};
MfptSweep mfpt_sweep(const MfptSweepConfig& c, bool quiet = false);
nlohmann::json mfpt_sweep_meta(const MfptSweepConfig& c);

// The Markov chain's mesh refinement at one (gait, σ): per mesh size in `res` (each on
// `base`'s other options), {res, dims, states, from_gait, qsd = 1/(1 − λ2), lambda2, seconds}.
nlohmann::json markov_convergence(const sim::WalkerInputs& in, double sigma, const std::vector<int>& res,
                                  const analysis::MarkovOptions& base);

}  // namespace kneewalk::study::terrain
