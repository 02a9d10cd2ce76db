#pragma once
// The gait sensitivity norm on rough ground (`kneewalk gsn`, Python's gsn(), paper/extra/gsn.toml):
// the H2 gain of the gait's step period, step length and speed to the ground height and to a hip
// kick, with a check of the linear prediction by walks on random ground; and the norm along the
// A_m and δ families for several foot radii.
//
//   kneewalk::study::gsn::Config c;          // the paper's gait
//   c.check.sigma = 1e-3;                    // also walk on N(0, σ²) ground
//   const auto r = kneewalk::study::gsn::run(c);
//   std::cout << kneewalk::study::gsn::sidecar(r).dump(2);  // what `kneewalk gsn --json` prints
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/gait.hpp"
#include "analysis/sweep.hpp"
#include "analysis/terrain.hpp"
#include "io/dataset.hpp"
#include "sim/walker.hpp"
#include "study/progress.hpp"

namespace kneewalk::study::gsn {

// The gait of a walker, found from the paper's fixed point (Newton, then settling), with its
// linearisation on rough ground; nullopt when there is no gait or it is at the edge of walking.
struct Gait {
  analysis::GaitFixedPoint gait;
  analysis::TerrainLinearisation lin;
  analysis::GaitSensitivityNorm gsn;
};
std::optional<Gait> terrain_gait(const sim::WalkerInputs& in, const Vec3& guess);

// The linear prediction against walks: `walks` walks of `steps` steps each on heights N(0, σ²)
// from the gait (walk i draws the heights of terrain walk i of `seed`). sigma 0: no check.
struct CheckConfig {
  double sigma = 0.0;  // [m]
  int walks = 50, steps = 2000;
  std::uint64_t seed = 1;
};
// The indicators' sample variances (the first 100 steps of each walk left out, about the mean of
// all walks) against the H2 prediction σ² Y_ii and against the same heights through the
// linearisation. `se_predicted`: the standard error of the ratio simulated / predicted from the
// spread of the per-walk ratios (its sampling error).
struct VarianceCheck {
  CheckConfig config;
  analysis::Indicators simulated, linear_walk, predicted, se_predicted;
};

// --- one gait --------------------------------------------------------------------------------
struct Config {
  sim::WalkerInputs model;  // Table I, the Section 5.2 reference, scuffing ending a step
  CheckConfig check;
  int threads = 0;  // 0: KNEEWALK_THREADS or all cores
};
struct Result {
  Gait gait;
  std::optional<VarianceCheck> check;  // when config.check.sigma > 0
};
// Throws std::runtime_error when there is no stable gait or a walk of the check falls,
// FieldError (check_walks, check_steps) for a check of fewer than 2 walks, of steps within its
// 100-step burn-in, or whose walks × steps would pass a few GB.
Result run(const Config& c, const Progress& progress = {});
// What `kneewalk gsn --json` prints: gsn_h, gsn_v, gain_h, gain_v, indicators, and
// variance_check (sigma, walks, steps, seed, the variances and the ratios simulated / predicted
// with their standard errors and simulated / same-heights linear walk) when there was one.
nlohmann::json sidecar(const Result& r);

// --- along the families ----------------------------------------------------------------------
struct FamiliesConfig {
  sim::WalkerInputs model;  // the base gait (scuffing as the paper's Sections 6.2–6.3)
  std::vector<double> radii{analysis::kPaperRadii.begin(), analysis::kPaperRadii.end()};
  std::vector<double> Am;     // the A_m family (other reference values as `model`)
  std::vector<double> delta;  // the δ family
  CheckConfig check;          // the linear prediction checked at `model`'s own gait
  int threads = 0;
};
// One per (radius, family, value), each family followed from its first value by continuation
// (the previous fixed point is the next guess).
struct FamilyPoint {
  double R = 0.0;
  std::string family;  // "Am" or "delta"
  double value = 0.0;
  std::optional<Gait> gait;  // nullopt: not converged
};
struct Families {
  FamiliesConfig config;
  std::vector<FamilyPoint> points;     // radius by radius, the A_m family before the δ one
  std::optional<VarianceCheck> check;  // when config.check.sigma > 0
  std::optional<Gait> nominal;         // `model`'s own gait
};
// Throws as run(Config) for the check; a family point without a gait is a row, not an error.
Families run(const FamiliesConfig& c, const Progress& progress = {});
// Columns R,family,value,converged,max_multiplier,step_period,speed,gsn_h,gsn_v,
// gain_T_h,gain_L_h,gain_v_h,gain_T_v,gain_L_v,gain_v_v (nan where not converged).
io::Dataset to_dataset(const Families& r);
// The model, the families, the channels and indicators, the variance check (with R) and the
// nominal gait's norms.
nlohmann::json sidecar(const Families& r);

}  // namespace kneewalk::study::gsn
