#include "study/gsn.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "analysis/parallel.hpp"
#include "model/fields.hpp"
#include "study/field_error.hpp"
#include "study/rough_ground.hpp"

namespace kneewalk::study::gsn {

using namespace kneewalk::analysis;

namespace {
constexpr int kSettleSteps = 200;

double max_multiplier(const GaitFixedPoint& g) {
  double m = 0.0;
  for (auto z : g.fp.multipliers) m = std::max(m, std::abs(z));
  return m;
}

// What a check holds in memory, refused before any walk when it would pass a few GB: per step
// the simulated and the linearised indicators and the height.
constexpr double kBytesPerCheckStep = 2 * sizeof(Indicators) + sizeof(double), kMaxCheckSteps = 2e7;

// Each walk starts at the gait, below the stationary spread: its first steps are left out
// (the slowest multiplier, below 0.9 for these gaits, leaves 0.9^100 ≈ 3e-5 of the start).
constexpr int kBurnIn = 100;

// The check's fields as Config names them: check_walks and check_steps (`check.walks`, `check.steps`).
void check_size(const CheckConfig& c) {
  if (c.walks < 2)
    throw FieldError({"variance check: ", "check_walks", " " + std::to_string(c.walks) + ": at least 2"});
  if (c.steps <= kBurnIn)
    throw FieldError(
        {"variance check: ", "check_steps",
         " " + std::to_string(c.steps) + ": must exceed the " + std::to_string(kBurnIn) + "-step burn-in"});
  if (const double total = double(c.walks) * c.steps; total > kMaxCheckSteps)
    throw FieldError({"variance check: ", "check_walks", " " + std::to_string(c.walks) + " x ", "check_steps",
                      " " + std::to_string(c.steps) + " = " + format_number(total) + " steps (about " +
                          format_number(total * kBytesPerCheckStep / 1e9) + " GB), over the limit of " +
                          format_number(kMaxCheckSteps) + "; give fewer walks or steps"});
}

// The check at `g`, the gait of `in` (its size checked before).
VarianceCheck variance_check(const Gait& g, const sim::WalkerInputs& in, const CheckConfig& c, int threads,
                             const Progress& progress) {
  const sim::Walker w = rough_ground::walker(in);
  std::vector<std::vector<Indicators>> simulated(static_cast<std::size_t>(c.walks)), linear(simulated.size());
  std::vector<std::string> failed(simulated.size());
  const ProgressFn advance = progress.phase("variance check", simulated.size());
  parallel_for(simulated.size(), thread_count(threads), [&](std::size_t i) {
    const std::vector<double> h = terrain_heights(c.seed, i, c.steps, c.sigma);
    TerrainWalk walk = indicator_walk(w, g.lin.x_star, h);
    if (walk.outcome != sim::Outcome::Walked) {
      failed[i] = "variance check: walk " + std::to_string(i) + " ended at step " + std::to_string(walk.y.size()) +
                  ": " + std::string(sim::to_string(walk.outcome));
    } else {
      simulated[i].assign(walk.y.begin() + kBurnIn, walk.y.end());
      const std::vector<Indicators> l = walk_linearised(g.lin, h);
      linear[i].assign(l.begin() + kBurnIn, l.end());
    }
    if (advance) advance();
  });
  for (const std::string& f : failed)
    if (!f.empty()) throw std::runtime_error(f);
  // Variances about the mean of all walks' steps (a walk's own mean would take ~τ/steps of the
  // variance with it, τ the indicators' correlation time); per walk, its mean square about that
  // mean, whose spread over the walks gives the standard error.
  const double kept = double(c.steps - kBurnIn);
  auto pooled = [&](const std::vector<std::vector<Indicators>>& y, std::vector<Indicators>* per_walk) {
    Indicators mean = Indicators::Zero(), var = Indicators::Zero();
    for (const auto& walk : y)
      for (const Indicators& v : walk) mean += v;
    mean /= kept * c.walks;
    for (const auto& walk : y) {
      Indicators m2 = Indicators::Zero();
      for (const Indicators& v : walk) m2 += (v - mean).cwiseAbs2();
      if (per_walk) per_walk->push_back(m2 / kept);
      var += m2;
    }
    return Indicators(var / (kept * c.walks - 1.0));
  };
  VarianceCheck v;
  v.config = c;
  v.predicted = (c.sigma * g.gsn.gain.col(0)).cwiseAbs2();
  std::vector<Indicators> per_walk;
  v.simulated = pooled(simulated, &per_walk);
  v.linear_walk = pooled(linear, nullptr);
  v.se_predicted = Indicators::Zero();
  for (const Indicators& s : per_walk) v.se_predicted += (s - v.simulated).cwiseQuotient(v.predicted).cwiseAbs2();
  v.se_predicted = (v.se_predicted / double((c.walks - 1) * c.walks)).cwiseSqrt();
  return v;
}

nlohmann::json check_json(const VarianceCheck& v) {
  nlohmann::json c{
      {"sigma", v.config.sigma}, {"walks", v.config.walks}, {"steps", v.config.steps}, {"seed", v.config.seed}};
  for (int i = 0; i < kIndicators; ++i) {
    c["simulated"].push_back(v.simulated[i]);
    c["linear_walk"].push_back(v.linear_walk[i]);
    c["predicted"].push_back(v.predicted[i]);
    c["ratio_simulated_to_predicted"].push_back(v.simulated[i] / v.predicted[i]);
    c["ratio_simulated_to_predicted_se"].push_back(v.se_predicted[i]);
    c["ratio_simulated_to_linear_walk"].push_back(v.simulated[i] / v.linear_walk[i]);
  }
  return c;
}

std::vector<std::string> family_columns() {
  return {"R",     "family",   "value",    "converged", "max_multiplier", "step_period", "speed",   "gsn_h",
          "gsn_v", "gain_T_h", "gain_L_h", "gain_v_h",  "gain_T_v",       "gain_L_v",    "gain_v_v"};
}
}  // namespace

std::optional<Gait> terrain_gait(const sim::WalkerInputs& in, const Vec3& guess) {
  const sim::Walker w(in.params, in.ref, in.sim());
  Gait g;
  g.gait = locate_gait(w, guess, kSettleSteps);
  if (!g.gait.fp.converged || !g.gait.fp.stable()) return std::nullopt;
  const auto lin = linearise_terrain_map(w, g.gait.fp.x);
  if (!lin) return std::nullopt;
  g.lin = *lin;
  g.gsn = gait_sensitivity_norm(g.lin);
  return g;
}

Result run(const Config& c, const Progress& progress) {
  std::optional<Gait> g = terrain_gait(c.model, paper_fixed_point());
  if (!g) throw std::runtime_error("gsn: no stable gait at these parameters");
  Result r{.gait = std::move(*g), .check = std::nullopt};
  if (c.check.sigma > 0.0) {
    check_size(c.check);
    r.check = variance_check(r.gait, c.model, c.check, c.threads, progress);
  }
  return r;
}

nlohmann::json sidecar(const Result& r) {
  const GaitSensitivityNorm& n = r.gait.gsn;
  nlohmann::json j{{"gsn_h", n.norm[0]},
                   {"gsn_v", n.norm[1]},
                   {"gain_h", {n.gain(0, 0), n.gain(1, 0), n.gain(2, 0)}},
                   {"gain_v", {n.gain(0, 1), n.gain(1, 1), n.gain(2, 1)}},
                   {"indicators", {"step_period", "step_length", "speed"}}};
  if (r.check) j["variance_check"] = check_json(*r.check);
  return j;
}

Families run(const FamiliesConfig& c, const Progress& progress) {
  Families r;
  r.config = c;
  if (c.check.sigma > 0.0) check_size(c.check);
  r.nominal = terrain_gait(c.model, paper_fixed_point());
  if (c.check.sigma > 0.0) {
    if (!r.nominal) throw std::runtime_error("variance check: no stable gait at these parameters");
    r.check = variance_check(*r.nominal, c.model, c.check, c.threads, progress);
  }
  struct Chain {
    double R;
    std::string family;
    const std::vector<double>* values;
  };
  std::vector<Chain> chains;
  for (double R : c.radii) {
    chains.push_back({R, "Am", &c.Am});
    chains.push_back({R, "delta", &c.delta});
  }
  std::vector<std::vector<FamilyPoint>> points(chains.size());
  const ProgressFn advance = progress.phase("gsn", chains.size());
  parallel_for(chains.size(), thread_count(c.threads), [&](std::size_t k) {
    const Chain& ch = chains[k];
    Vec3 guess = paper_fixed_point();
    for (double v : *ch.values) {
      sim::WalkerInputs in = c.model;
      in.params.R = ch.R;
      (ch.family == "Am" ? in.ref.Am : in.ref.delta) = v;
      FamilyPoint p{.R = ch.R, .family = ch.family, .value = v, .gait = terrain_gait(in, guess)};
      if (p.gait) guess = p.gait->gait.fp.x;
      points[k].push_back(std::move(p));
    }
    if (advance) advance();
  });
  for (auto& chain : points)
    for (auto& p : chain) r.points.push_back(std::move(p));
  return r;
}

io::Dataset to_dataset(const Families& r) {
  io::Dataset d(family_columns());
  for (const FamilyPoint& p : r.points) {
    std::vector<std::string> row{io::number(p.R), p.family, io::number(p.value)};
    if (!p.gait) {
      row.push_back("0");
      row.resize(family_columns().size(), "nan");
    } else {
      const Gait& g = *p.gait;
      row.push_back("1");
      row.push_back(io::number(max_multiplier(g.gait)));
      row.push_back(io::number(g.lin.y_star[0]));
      row.push_back(io::number(g.lin.y_star[2]));
      row.push_back(io::number(g.gsn.norm[0]));
      row.push_back(io::number(g.gsn.norm[1]));
      for (int ch = 0; ch < kChannels; ++ch)
        for (int i = 0; i < kIndicators; ++i) row.push_back(io::number(g.gsn.gain(i, ch)));
    }
    d.add_row(std::move(row));
  }
  return d;
}

nlohmann::json sidecar(const Families& r) {
  const FamiliesConfig& c = r.config;
  nlohmann::json j = rough_ground::model_json(c.model);
  j["study"] = "gait-sensitivity-norm";
  j["radii"] = c.radii;
  j["Am"] = c.Am;
  j["delta"] = c.delta;
  j["channels"] = {"h: ground height [m]", "v: hip-velocity kick after heel strike [m/s]"};
  j["indicators"] = {"T: step period [s]", "L: step length [m]", "v: speed [m/s]"};
  if (r.check) {
    nlohmann::json check = check_json(*r.check);
    check["R"] = c.model.params.R;
    j["variance_check"] = check;
  }
  if (r.nominal) j["nominal"] = {{"gsn_h", r.nominal->gsn.norm[0]}, {"gsn_v", r.nominal->gsn.norm[1]}};
  return j;
}

}  // namespace kneewalk::study::gsn
