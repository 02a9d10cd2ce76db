#include "study/terrain.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "analysis/gait.hpp"
#include "analysis/parallel.hpp"
#include "io/progress.hpp"
#include "model/fields.hpp"
#include "study/params_json.hpp"

namespace kneewalk::study::terrain {

using namespace kneewalk::analysis;

namespace {
constexpr int kSettleSteps = 200;

double max_multiplier(const GaitFixedPoint& g) {
  double m = 0.0;
  for (auto z : g.fp.multipliers) m = std::max(m, std::abs(z));
  return m;
}

// The walker of the rough-ground walks: they need no work integral (the trajectories are the
// same with or without it: `cmp` of the mfpt datasets).
sim::Walker rough_walker(const sim::WalkerInputs& in) {
  sim::SimOptions o = in.sim();
  o.measure_work = false;
  return sim::Walker(in.params, in.ref, o);
}

nlohmann::json model_json(const sim::WalkerInputs& in) {
  return {{"model", to_json(in.params)}, {"reference", to_json(in.ref)}, {"scuffing", sim::to_string(in.scuffing)}};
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

std::vector<std::string> gsn_columns() {
  return {"R",        "family",   "value",    "converged", "max_multiplier", "step_period", "speed", "gsn_h",
          "gsn_v",    "gain_T_h", "gain_L_h", "gain_v_h",  "gain_T_v",       "gain_L_v",    "gain_v_v"};
}

io::Dataset gsn_run(const GsnConfig& c) {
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
  std::vector<std::vector<std::vector<std::string>>> rows(chains.size());
  parallel_for(chains.size(), thread_count(c.threads), [&](std::size_t k) {
    const Chain& ch = chains[k];
    Vec3 guess = paper_fixed_point();
    for (double v : *ch.values) {
      sim::WalkerInputs in = c.model;
      in.params.R = ch.R;
      (ch.family == "Am" ? in.ref.Am : in.ref.delta) = v;
      std::vector<std::string> r{io::number(ch.R), ch.family, io::number(v)};
      const std::optional<Gait> g = terrain_gait(in, guess);
      if (!g) {
        r.push_back("0");
        r.resize(gsn_columns().size(), "nan");
      } else {
        guess = g->gait.fp.x;
        r.push_back("1");
        r.push_back(io::number(max_multiplier(g->gait)));
        r.push_back(io::number(g->lin.y_star[0]));
        r.push_back(io::number(g->lin.y_star[2]));
        r.push_back(io::number(g->gsn.norm[0]));
        r.push_back(io::number(g->gsn.norm[1]));
        for (int ch2 = 0; ch2 < kChannels; ++ch2)
          for (int i = 0; i < kIndicators; ++i) r.push_back(io::number(g->gsn.gain(i, ch2)));
      }
      rows[k].push_back(std::move(r));
    }
  });
  io::Dataset d(gsn_columns());
  for (auto& chain : rows)
    for (auto& r : chain) d.add_row(std::move(r));
  return d;
}

nlohmann::json gsn_meta(const GsnConfig& c) {
  nlohmann::json j = model_json(c.model);
  j["study"] = "gait-sensitivity-norm";
  j["radii"] = c.radii;
  j["Am"] = c.Am;
  j["delta"] = c.delta;
  j["channels"] = {"h: ground height [m]", "v: hip-velocity kick after heel strike [m/s]"};
  j["indicators"] = {"T: step period [s]", "L: step length [m]", "v: speed [m/s]"};
  return j;
}

namespace {
// What a run holds in memory, refused before any walk when it would pass a few GB: per walk of
// an MFPT run its index, its outcome and the dataset row's three cells; per step of the
// variance check the simulated and the linearised indicators and the height.
constexpr double kBytesPerWalk = 200, kMaxMfptWalks = 1e7;
constexpr double kBytesPerCheckStep = 2 * sizeof(Indicators) + sizeof(double), kMaxCheckSteps = 2e7;
std::string gigabytes(double bytes) { return format_number(bytes / 1e9) + " GB"; }
}  // namespace

VarianceCheck variance_check(const sim::WalkerInputs& in, double sigma, int walks, int steps, std::uint64_t seed,
                             int threads) {
  // Each walk starts at the gait, below the stationary spread: its first steps are left out
  // (the slowest multiplier, below 0.9 for these gaits, leaves 0.9^100 ≈ 3e-5 of the start).
  constexpr int kBurnIn = 100;
  if (walks < 2) throw std::invalid_argument("variance check: walks " + std::to_string(walks) + ": at least 2");
  if (steps <= kBurnIn)
    throw std::invalid_argument("variance check: --steps " + std::to_string(steps) + ": must exceed the " +
                                std::to_string(kBurnIn) + "-step burn-in");
  if (const double total = double(walks) * steps; total > kMaxCheckSteps)
    throw ParameterError("variance check: --walks " + std::to_string(walks) + " x --steps " +
                                std::to_string(steps) + " = " + format_number(total) + " steps (about " +
                                gigabytes(total * kBytesPerCheckStep) + "), over the limit of " +
                                format_number(kMaxCheckSteps) + "; give fewer walks or steps");
  const std::optional<Gait> g = terrain_gait(in, paper_fixed_point());
  if (!g) throw std::runtime_error("variance check: no stable gait at these parameters");
  const sim::Walker w = rough_walker(in);
  std::vector<std::vector<Indicators>> simulated(static_cast<std::size_t>(walks)), linear(simulated.size());
  std::vector<std::string> failed(simulated.size());
  parallel_for(simulated.size(), thread_count(threads), [&](std::size_t i) {
    const std::vector<double> h = terrain_heights(seed, i, steps, sigma);
    TerrainWalk walk = indicator_walk(w, g->lin.x_star, h);
    if (walk.outcome != sim::Outcome::Walked) {
      failed[i] = "variance check: walk " + std::to_string(i) + " ended at step " + std::to_string(walk.y.size()) +
                  ": " + std::string(sim::to_string(walk.outcome));
      return;
    }
    simulated[i].assign(walk.y.begin() + kBurnIn, walk.y.end());
    const std::vector<Indicators> l = walk_linearised(g->lin, h);
    linear[i].assign(l.begin() + kBurnIn, l.end());
  });
  for (const std::string& f : failed)
    if (!f.empty()) throw std::runtime_error(f);
  // Variances about the mean of all walks' steps (a walk's own mean would take ~τ/steps of the
  // variance with it, τ the indicators' correlation time); per walk, its mean square about that
  // mean, whose spread over the walks gives the standard error.
  const double kept = double(steps - kBurnIn);
  auto pooled = [&](const std::vector<std::vector<Indicators>>& y, std::vector<Indicators>* per_walk) {
    Indicators mean = Indicators::Zero(), var = Indicators::Zero();
    for (const auto& walk : y)
      for (const Indicators& v : walk) mean += v;
    mean /= kept * walks;
    for (const auto& walk : y) {
      Indicators m2 = Indicators::Zero();
      for (const Indicators& v : walk) m2 += (v - mean).cwiseAbs2();
      if (per_walk) per_walk->push_back(m2 / kept);
      var += m2;
    }
    return Indicators(var / (kept * walks - 1.0));
  };
  VarianceCheck v;
  v.walks = walks;
  v.steps = steps;
  v.predicted = (sigma * g->gsn.gain.col(0)).cwiseAbs2();
  std::vector<Indicators> per_walk;
  v.simulated = pooled(simulated, &per_walk);
  v.linear_walk = pooled(linear, nullptr);
  v.se_predicted = Indicators::Zero();
  for (const Indicators& s : per_walk) v.se_predicted += (s - v.simulated).cwiseQuotient(v.predicted).cwiseAbs2();
  v.se_predicted = (v.se_predicted / double((walks - 1) * walks)).cwiseSqrt();
  return v;
}

nlohmann::json variance_check_json(const VarianceCheck& v, double sigma, std::uint64_t seed) {
  nlohmann::json c{{"sigma", sigma}, {"walks", v.walks}, {"steps", v.steps}, {"seed", seed}};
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

namespace {
std::vector<std::string> mfpt_columns() { return {"walk", "steps", "fell"}; }

nlohmann::json mfpt_run_meta(const MfptConfig& c, const Vec3& fixed_point) {
  nlohmann::json j = model_json(c.model);
  j["study"] = "mfpt";
  j["sigma"] = c.sigma;
  j["walks"] = c.walks;
  j["cap"] = c.cap;
  j["seed"] = c.seed;
  j["fixed_point"] = {fixed_point[0], fixed_point[1], fixed_point[2]};
  j["estimate_rule"] = "MFPT = attempted steps / falls (failing steps included), 95 % interval from the Poisson count";
  return j;
}

MfptEstimate estimate_of(const io::Dataset& d) {
  const auto steps = d.numbers("steps"), fell = d.numbers("fell");
  std::vector<FirstPassage> f(steps.size());
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = {int(steps[i]), fell[i] != 0.0};
  return estimate_mfpt(f);
}
}  // namespace

nlohmann::json estimate_json(const MfptEstimate& e) {
  return {{"walks", e.walks}, {"falls", e.falls}, {"capped", e.capped}, {"steps", e.steps},
          {"mfpt", e.mfpt},   {"lo", e.lo},       {"hi", std::isfinite(e.hi) ? nlohmann::json(e.hi) : nlohmann::json()}};
}

namespace {
// The dataset and meta of walks idx[k] → out[k] of a run (a shard's, or the whole run's).
MfptRun mfpt_result(const MfptConfig& c, const Vec3& fixed_point, const std::vector<std::size_t>& idx,
                    const std::vector<FirstPassage>& out) {
  MfptRun r;
  r.data = io::Dataset(mfpt_columns());
  for (std::size_t k = 0; k < idx.size(); ++k)
    r.data.add_row({std::to_string(idx[k]), std::to_string(out[k].steps), out[k].fell ? "1" : "0"});
  r.estimate = estimate_mfpt(out);
  r.meta = mfpt_run_meta(c, fixed_point);
  if (c.shard.count > 1)
    r.meta["shard"] = {{"index", c.shard.index}, {"count", c.shard.count}};
  else
    r.meta["estimate"] = estimate_json(r.estimate);
  return r;
}

Gait mfpt_gait(const MfptConfig& c) {
  if (!(c.sigma > 0.0)) throw std::invalid_argument("--sigma " + io::number(c.sigma) + ": must be positive");
  if (c.walks > kMaxMfptWalks)
    throw ParameterError("--walks " + std::to_string(c.walks) + ": about " + gigabytes(c.walks * kBytesPerWalk) +
                                " of walk records, over the limit of " + format_number(kMaxMfptWalks) + " walks");
  const std::optional<Gait> g = terrain_gait(c.model, paper_fixed_point());
  if (!g) throw std::runtime_error("mfpt: no stable gait at these parameters");
  return *g;
}
}  // namespace

MfptRun mfpt_run(const MfptConfig& c, bool quiet) {
  const Gait g = mfpt_gait(c);
  const sim::Walker w = rough_walker(c.model);
  const std::vector<std::size_t> idx = shard_indices(static_cast<std::size_t>(c.walks), c.shard);
  std::vector<FirstPassage> out(idx.size());
  io::Progress progress(quiet ? std::string() : "mfpt", idx.size());
  parallel_for(idx.size(), thread_count(c.threads), [&](std::size_t k) {
    out[k] = first_passage(w, g.lin.x_star, c.seed, idx[k], c.sigma, c.cap);
    progress.advance();
  });
  return mfpt_result(c, g.gait.fp.x, idx, out);
}

MfptRun mfpt_whole(const MfptConfig& c, const std::vector<FirstPassage>& walks) {
  if (walks.size() != static_cast<std::size_t>(c.walks))
    throw std::runtime_error("mfpt: " + std::to_string(walks.size()) + " walks gathered, the run has " +
                             std::to_string(c.walks));
  MfptConfig whole = c;
  whole.shard = {};
  std::vector<std::size_t> idx(walks.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  return mfpt_result(whole, mfpt_gait(c).gait.fp.x, idx, walks);
}

namespace {
// A part's rows are checked like any input before they count: a walk index of the run, a whole
// number of steps within the cap, a fall flag of 0 or 1. The estimate would otherwise turn
// "steps = nan" into a number.
void check_mfpt_rows(const std::string& path, const io::Dataset& d, double walks, double cap) {
  const auto walk = d.numbers("walk"), steps = d.numbers("steps"), fell = d.numbers("fell");
  auto fail = [&](std::size_t r, const char* col, double v, const std::string& why) {
    throw std::runtime_error(path + ": row " + std::to_string(r + 1) + ", " + col + " = " + format_number(v) + ": " + why);
  };
  const Range walk_index = Range::count(0, walks - 1), step_count = Range::count(0, cap);
  for (std::size_t r = 0; r < d.rows(); ++r) {
    if (!walk_index.contains(walk[r])) fail(r, "walk", walk[r], "must be " + walk_index.describe());
    if (!step_count.contains(steps[r])) fail(r, "steps", steps[r], "must be " + step_count.describe() + " (the cap)");
    if (fell[r] != 0.0 && fell[r] != 1.0) fail(r, "fell", fell[r], "must be 0 or 1");
  }
}
}  // namespace

MfptRun mfpt_merge(const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::runtime_error("mfpt-merge: no parts given");
  nlohmann::json run;
  int count = 0;
  std::vector<std::string> seen;
  std::vector<std::vector<std::string>> rows;
  for (const auto& path : paths) {
    nlohmann::json meta = io::read_sidecar(path);
    if (!meta.contains("shard")) throw std::runtime_error(path + ": not an mfpt shard (its sidecar has no \"shard\")");
    const int index = meta["shard"]["index"].get<int>(), n = meta["shard"]["count"].get<int>();
    for (const char* k : {"shard", "provenance", "data"}) meta.erase(k);
    if (run.is_null()) {
      if (meta.value("study", "") != "mfpt") throw std::runtime_error(path + ": not an mfpt dataset");
      run = meta;
      count = n;
      seen.assign(static_cast<std::size_t>(n), "");
    } else if (meta != run || n != count) {
      throw std::runtime_error(path + ": from a different run than " + paths.front());
    }
    if (index < 0 || index >= count) throw std::runtime_error(path + ": shard index out of range");
    if (!seen[static_cast<std::size_t>(index)].empty())
      throw std::runtime_error(path + ": shard " + std::to_string(index) + " given twice");
    seen[static_cast<std::size_t>(index)] = path;
    const io::Dataset d = io::read_csv(path);
    if (d.columns() != mfpt_columns()) throw std::runtime_error(path + ": not an mfpt dataset (columns differ)");
    check_mfpt_rows(path, d, run.at("walks").get<double>(), run.at("cap").get<double>());
    for (std::size_t r = 0; r < d.rows(); ++r) rows.push_back({d.cell(r, 0), d.cell(r, 1), d.cell(r, 2)});
  }
  for (int k = 0; k < count; ++k)
    if (seen[static_cast<std::size_t>(k)].empty())
      throw std::runtime_error("mfpt-merge: shard " + std::to_string(k) + "/" + std::to_string(count) + " is missing");
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return std::stoull(a[0]) < std::stoull(b[0]); });
  const std::size_t walks = run.at("walks").get<std::size_t>();
  if (rows.size() != walks)
    throw std::runtime_error("mfpt-merge: " + std::to_string(rows.size()) + " walks, the run has " + std::to_string(walks));
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (std::stoull(rows[r][0]) != r) throw std::runtime_error("mfpt-merge: walk " + rows[r][0] + " appears twice");
  MfptRun m;
  m.data = io::Dataset(mfpt_columns());
  for (auto& r : rows) m.data.add_row(std::move(r));
  m.estimate = estimate_of(m.data);
  m.meta = run;
  m.meta["estimate"] = estimate_json(m.estimate);
  return m;
}

MfptSweep mfpt_sweep(const MfptSweepConfig& c, bool quiet) {
  io::Dataset d({"R", "sigma", "walks", "falls", "capped", "mfpt", "lo", "hi", "lambda2", "markov_mfpt",
                 "markov_from_gait"});
  nlohmann::json rows = nlohmann::json::array();
  int within = 0, compared = 0;
  bool decreasing = true;
  for (double R : c.radii) {
    double previous = std::numeric_limits<double>::infinity();
    sim::WalkerInputs in = c.model;
    in.params.R = R;
    const std::optional<Gait> g = terrain_gait(in, paper_fixed_point());
    if (!g) throw std::runtime_error("mfpt sweep: no stable gait at R = " + io::number(R));
    const sim::Walker w = rough_walker(in);
    for (double sigma : c.sigmas) {
      MfptConfig m;
      m.model = in;
      m.sigma = sigma;
      m.walks = c.walks;
      m.cap = c.cap;
      m.seed = c.seed;
      m.threads = c.threads;
      const MfptRun run = mfpt_run(m, quiet);
      MarkovOptions mo = c.markov;
      mo.threads = c.threads;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const MarkovResult mk = c.with_markov ? markov_mfpt(w, g->lin, sigma, mo)
                                            : MarkovResult{.lambda2 = nan, .mfpt = nan, .mfpt_from_gait = nan};
      const MfptEstimate& e = run.estimate;
      d.add_row({io::number(R), io::number(sigma), std::to_string(e.walks), std::to_string(e.falls),
                 std::to_string(e.capped), io::number(e.mfpt), io::number(e.lo), io::number(e.hi),
                 io::number(mk.lambda2), io::number(mk.mfpt), io::number(mk.mfpt_from_gait)});
      // The Monte Carlo walks start at the gait: the chain's expected time from the gait's node
      // is the like-for-like estimate (1/(1 − λ2) starts from the quasi-stationary distribution).
      const bool in_ci = c.with_markov && e.falls >= 10 && mk.mfpt_from_gait >= e.lo && mk.mfpt_from_gait <= e.hi;
      if (c.with_markov && e.falls >= 10) {
        ++compared;
        within += in_ci ? 1 : 0;
      }
      decreasing = decreasing && e.mfpt <= previous;
      previous = e.mfpt;
      rows.push_back({{"R", R}, {"sigma", sigma}, {"mfpt", e.mfpt}, {"lo", e.lo},
                      {"hi", std::isfinite(e.hi) ? nlohmann::json(e.hi) : nlohmann::json()}, {"falls", e.falls},
                      {"capped", e.capped}, {"markov_mfpt", mk.mfpt}, {"markov_from_gait", mk.mfpt_from_gait},
                      {"lambda2", mk.lambda2}, {"markov_within_ci", in_ci}});
    }
  }
  MfptSweep out;
  out.data = std::move(d);
  out.summary = {{"rows", rows},
                 {"compared", compared},
                 {"markov_within_ci", within},
                 {"mfpt_decreases_with_sigma", decreasing}};
  return out;
}

nlohmann::json mfpt_sweep_meta(const MfptSweepConfig& c) {
  nlohmann::json j = model_json(c.model);
  j["study"] = "mfpt-sweep";
  j["radii"] = c.radii;
  j["sigmas"] = c.sigmas;
  j["walks"] = c.walks;
  j["cap"] = c.cap;
  j["seed"] = c.seed;
  if (c.with_markov)
    j["markov"] = {{"res", c.markov.res}, {"dims", c.markov.dims}, {"span", c.markov.span}, {"nodes", c.markov.nodes}};
  return j;
}

nlohmann::json markov_convergence(const sim::WalkerInputs& in, double sigma, const std::vector<int>& res,
                                  const MarkovOptions& base) {
  const std::optional<Gait> g = terrain_gait(in, paper_fixed_point());
  if (!g) throw std::runtime_error("markov convergence: no stable gait at these parameters");
  const sim::Walker w = rough_walker(in);
  nlohmann::json rows = nlohmann::json::array();
  for (const int n : res) {
    MarkovOptions o = base;
    o.res = n;
    const auto t0 = std::chrono::steady_clock::now();
    const MarkovResult mk = markov_mfpt(w, g->lin, sigma, o);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rows.push_back({{"res", n}, {"dims", o.dims}, {"states", mk.states}, {"from_gait", mk.mfpt_from_gait},
                    {"qsd", mk.mfpt}, {"lambda2", mk.lambda2}, {"seconds", seconds}});
  }
  return rows;
}

}  // namespace kneewalk::study::terrain
