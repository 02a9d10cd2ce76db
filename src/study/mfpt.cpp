#include "study/mfpt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "analysis/parallel.hpp"
#include "model/fields.hpp"
#include "study/field_error.hpp"
#include "study/gsn.hpp"
#include "study/optimize.hpp"
#include "study/rough_ground.hpp"

namespace kneewalk::study::mfpt {

using namespace kneewalk::analysis;

namespace {
// What a run holds in memory, refused before any walk when it would pass a few GB: per walk its
// index, its outcome and the dataset row's three cells.
constexpr double kBytesPerWalk = 200, kMaxMfptWalks = 1e7;

std::vector<std::string> columns() { return {"walk", "steps", "fell"}; }

nlohmann::json null_if_infinite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

gsn::Gait gait_of(const Config& c) {
  if (!(c.sigma > 0.0)) throw FieldError("sigma", io::number(c.sigma) + ": must be positive");
  if (c.walks > kMaxMfptWalks)
    throw FieldError("walks", std::to_string(c.walks) + ": about " + format_number(c.walks * kBytesPerWalk / 1e9) +
                                  " GB of walk records, over the limit of " + format_number(kMaxMfptWalks) + " walks");
  const std::optional<gsn::Gait> g = gsn::terrain_gait(c.model, paper_fixed_point());
  if (!g) throw std::runtime_error("mfpt: no stable gait at these parameters");
  return *g;
}

io::Dataset walk_table(const std::vector<std::size_t>& walk, const std::vector<FirstPassage>& passages) {
  io::Dataset d(columns());
  for (std::size_t k = 0; k < walk.size(); ++k)
    d.add_row({std::to_string(walk[k]), std::to_string(passages[k].steps), passages[k].fell ? "1" : "0"});
  return d;
}
}  // namespace

Result run(const Config& c, const Progress& progress) {
  const gsn::Gait g = gait_of(c);
  const sim::Walker w = rough_ground::walker(c.model);
  Result r;
  r.config = c;
  r.fixed_point = g.gait.fp.x;
  r.walk = shard_indices(static_cast<std::size_t>(c.walks), c.shard);
  r.passages.resize(r.walk.size());
  const ProgressFn advance = progress.phase("mfpt", r.walk.size());
  parallel_for(r.walk.size(), thread_count(c.threads), [&](std::size_t k) {
    r.passages[k] = first_passage(w, g.lin.x_star, c.seed, r.walk[k], c.sigma, c.cap);
    if (advance) advance();
  });
  r.estimate = estimate_mfpt(r.passages);
  return r;
}

Result whole(const Config& c, const std::vector<FirstPassage>& walks) {
  if (walks.size() != static_cast<std::size_t>(c.walks))
    throw std::runtime_error("mfpt: " + std::to_string(walks.size()) + " walks gathered, the run has " +
                             std::to_string(c.walks));
  Result r;
  r.config = c;
  r.config.shard = {};
  r.fixed_point = gait_of(c).gait.fp.x;
  r.walk.resize(walks.size());
  for (std::size_t i = 0; i < r.walk.size(); ++i) r.walk[i] = i;
  r.passages = walks;
  r.estimate = estimate_mfpt(r.passages);
  return r;
}

io::Dataset to_dataset(const Result& r) { return walk_table(r.walk, r.passages); }

nlohmann::json sidecar(const Result& r) {
  const Config& c = r.config;
  nlohmann::json j = rough_ground::model_json(c.model);
  j["study"] = "mfpt";
  j["sigma"] = c.sigma;
  j["walks"] = c.walks;
  j["cap"] = c.cap;
  j["seed"] = c.seed;
  j["fixed_point"] = {r.fixed_point[0], r.fixed_point[1], r.fixed_point[2]};
  j["estimate_rule"] = "MFPT = attempted steps / falls (failing steps included), 95 % interval from the Poisson count";
  if (c.shard.count > 1)
    j["shard"] = {{"index", c.shard.index}, {"count", c.shard.count}};
  else
    j["estimate"] = estimate_json(r.estimate);
  return j;
}

nlohmann::json estimate_json(const MfptEstimate& e) {
  return {{"walks", e.walks}, {"falls", e.falls}, {"capped", e.capped},          {"steps", e.steps},
          {"mfpt", e.mfpt},   {"lo", e.lo},       {"hi", null_if_infinite(e.hi)}};
}

namespace {
// A part's rows are checked like any input before they count: a walk index of the run, a whole
// number of steps within the cap, a fall flag of 0 or 1. The estimate would otherwise turn
// "steps = nan" into a number.
void check_rows(const std::string& path, const io::Dataset& d, double walks, double cap) {
  const auto walk = d.numbers("walk"), steps = d.numbers("steps"), fell = d.numbers("fell");
  auto fail = [&](std::size_t r, const char* col, double v, const std::string& why) {
    throw std::runtime_error(path + ": row " + std::to_string(r + 1) + ", " + col + " = " + format_number(v) + ": " +
                             why);
  };
  const ValueDomain walk_index = ValueDomain::count(0, walks - 1), step_count = ValueDomain::count(0, cap);
  for (std::size_t r = 0; r < d.rows(); ++r) {
    if (!walk_index.contains(walk[r])) fail(r, "walk", walk[r], "must be " + walk_index.describe());
    if (!step_count.contains(steps[r])) fail(r, "steps", steps[r], "must be " + step_count.describe() + " (the cap)");
    if (fell[r] != 0.0 && fell[r] != 1.0) fail(r, "fell", fell[r], "must be 0 or 1");
  }
}
}  // namespace

Merged merge(const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::runtime_error("mfpt-merge: no parts given");
  nlohmann::json run;
  int count = 0;
  std::vector<std::string> seen;
  std::vector<std::pair<std::size_t, FirstPassage>> rows;  // (walk, its passage)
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
    if (d.columns() != columns()) throw std::runtime_error(path + ": not an mfpt dataset (columns differ)");
    check_rows(path, d, run.at("walks").get<double>(), run.at("cap").get<double>());
    const auto walk = d.numbers("walk"), steps = d.numbers("steps"), fell = d.numbers("fell");
    for (std::size_t r = 0; r < d.rows(); ++r)
      rows.push_back({static_cast<std::size_t>(walk[r]), {static_cast<int>(steps[r]), fell[r] != 0.0}});
  }
  for (int k = 0; k < count; ++k)
    if (seen[static_cast<std::size_t>(k)].empty())
      throw std::runtime_error("mfpt-merge: shard " + std::to_string(k) + "/" + std::to_string(count) + " is missing");
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::size_t walks = run.at("walks").get<std::size_t>();
  if (rows.size() != walks)
    throw std::runtime_error("mfpt-merge: " + std::to_string(rows.size()) + " walks, the run has " +
                             std::to_string(walks));
  Merged m;
  m.run = std::move(run);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].first != r)
      throw std::runtime_error("mfpt-merge: walk " + std::to_string(rows[r].first) + " appears twice");
    m.passages.push_back(rows[r].second);
  }
  m.estimate = estimate_mfpt(m.passages);
  return m;
}

io::Dataset to_dataset(const Merged& m) {
  std::vector<std::size_t> walk(m.passages.size());
  for (std::size_t i = 0; i < walk.size(); ++i) walk[i] = i;
  return walk_table(walk, m.passages);
}

nlohmann::json sidecar(const Merged& m) {
  nlohmann::json j = m.run;
  j["estimate"] = estimate_json(m.estimate);
  return j;
}

Sweep run(const SweepConfig& c, const Progress& progress) {
  Sweep out;
  out.config = c;
  for (double R : c.radii) {
    double previous = std::numeric_limits<double>::infinity();
    sim::WalkerInputs in = c.model;
    in.params.R = R;
    const std::optional<gsn::Gait> g = gsn::terrain_gait(in, paper_fixed_point());
    if (!g) throw std::runtime_error("mfpt sweep: no stable gait at R = " + io::number(R));
    const sim::Walker w = rough_ground::walker(in);
    for (double sigma : c.sigmas) {
      Config m;
      m.model = in;
      m.sigma = sigma;
      m.walks = c.walks;
      m.cap = c.cap;
      m.seed = c.seed;
      m.threads = c.threads;
      SweepPoint p;
      p.R = R;
      p.sigma = sigma;
      p.estimate = run(m, progress).estimate;
      MarkovOptions mo = c.markov;
      mo.threads = c.threads;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      p.markov = c.with_markov ? markov_mfpt(w, g->lin, sigma, mo)
                               : MarkovResult{.lambda2 = nan, .mfpt = nan, .mfpt_from_gait = nan};
      // The Monte Carlo walks start at the gait: the chain's expected time from the gait's node
      // is the like-for-like estimate (1/(1 − λ2) starts from the quasi-stationary distribution).
      const MfptEstimate& e = p.estimate;
      if (c.with_markov && e.falls >= 10) {
        p.markov_within_ci = p.markov.mfpt_from_gait >= e.lo && p.markov.mfpt_from_gait <= e.hi;
        ++out.compared;
        out.markov_within_ci += p.markov_within_ci ? 1 : 0;
      }
      out.mfpt_decreases_with_sigma = out.mfpt_decreases_with_sigma && e.mfpt <= previous;
      previous = e.mfpt;
      out.points.push_back(p);
    }
  }
  return out;
}

io::Dataset to_dataset(const Sweep& s) {
  io::Dataset d(
      {"R", "sigma", "walks", "falls", "capped", "mfpt", "lo", "hi", "lambda2", "markov_mfpt", "markov_from_gait"});
  for (const SweepPoint& p : s.points) {
    const MfptEstimate& e = p.estimate;
    d.add_row({io::number(p.R), io::number(p.sigma), std::to_string(e.walks), std::to_string(e.falls),
               std::to_string(e.capped), io::number(e.mfpt), io::number(e.lo), io::number(e.hi),
               io::number(p.markov.lambda2), io::number(p.markov.mfpt), io::number(p.markov.mfpt_from_gait)});
  }
  return d;
}

nlohmann::json summary(const Sweep& s) {
  nlohmann::json rows = nlohmann::json::array();
  for (const SweepPoint& p : s.points) {
    const MfptEstimate& e = p.estimate;
    rows.push_back({{"R", p.R},
                    {"sigma", p.sigma},
                    {"mfpt", e.mfpt},
                    {"lo", e.lo},
                    {"hi", null_if_infinite(e.hi)},
                    {"falls", e.falls},
                    {"capped", e.capped},
                    {"markov_mfpt", p.markov.mfpt},
                    {"markov_from_gait", p.markov.mfpt_from_gait},
                    {"lambda2", p.markov.lambda2},
                    {"markov_within_ci", p.markov_within_ci}});
  }
  return {{"rows", rows},
          {"compared", s.compared},
          {"markov_within_ci", s.markov_within_ci},
          {"mfpt_decreases_with_sigma", s.mfpt_decreases_with_sigma}};
}

namespace {
nlohmann::json sweep_config_json(const SweepConfig& c) {
  nlohmann::json j = rough_ground::model_json(c.model);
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
}  // namespace

nlohmann::json sidecar(const Sweep& s) {
  nlohmann::json j = sweep_config_json(s.config);
  j["summary"] = summary(s);
  return j;
}

Convergence run(const ConvergenceConfig& c, const Progress& progress) {
  const std::optional<gsn::Gait> g = gsn::terrain_gait(c.model, paper_fixed_point());
  if (!g) throw std::runtime_error("markov convergence: no stable gait at these parameters");
  const sim::Walker w = rough_ground::walker(c.model);
  Convergence out;
  out.config = c;
  const ProgressFn advance = progress.phase("markov", c.res.size());
  for (const int n : c.res) {
    MarkovOptions o = c.markov;
    o.res = n;
    out.rows.push_back({.res = n, .markov = markov_mfpt(w, g->lin, c.sigma, o)});
    if (advance) advance();
  }
  return out;
}

nlohmann::json sidecar(const Convergence& c) {
  nlohmann::json rows = nlohmann::json::array();
  for (const ConvergenceRow& r : c.rows)
    rows.push_back({{"res", r.res},
                    {"dims", c.config.markov.dims},
                    {"states", r.markov.states},
                    {"from_gait", r.markov.mfpt_from_gait},
                    {"qsd", r.markov.mfpt},
                    {"lambda2", r.markov.lambda2}});
  return {{"R", c.config.model.params.R}, {"sigma", c.config.sigma}, {"rows", rows}};
}

Tradeoff tradeoff(const TradeoffConfig& c, const Progress& progress) {
  optimize::Config oc;
  oc.model.params = c.sweep.model.params;
  oc.model.ref = c.sweep.model.ref;
  oc.starts = c.optimum_starts;
  oc.threads = c.sweep.threads;
  const optimize::Result best = optimize::run(oc);
  const analysis::GaitPoint* o = optimize::optimum(best);
  if (!o) throw std::runtime_error("mfpt: the optimiser found no feasible gait");
  Tradeoff out{c, {}, true};
  const std::pair<const char*, const analysis::GaitPoint*> gaits[] = {{"nominal", &best.paper}, {"optimal", o}};
  for (const auto& [name, g] : gaits) {
    SweepConfig t = c.sweep;
    t.model.ref = g->ref;
    t.radii = {c.sweep.model.params.R};
    t.sigmas = c.sigmas;
    t.with_markov = false;
    out.gaits.push_back({name, g->ref, g->descriptors.specific_resistance, run(t, progress)});
  }
  const std::vector<SweepPoint>& nominal = out.gaits[0].sweep.points;
  const std::vector<SweepPoint>& optimal = out.gaits[1].sweep.points;
  for (std::size_t r = 0; r < nominal.size(); ++r)
    out.least_mu_falls_sooner = out.least_mu_falls_sooner && std::isfinite(optimal[r].estimate.hi) &&
                                optimal[r].estimate.hi < nominal[r].estimate.lo;
  return out;
}

io::Dataset to_dataset(const Tradeoff& t) {
  io::Dataset d({"gait", "Am", "Tset", "delta", "mu", "sigma", "walks", "falls", "capped", "mfpt", "lo", "hi"});
  for (const TradeoffGait& g : t.gaits)
    for (const SweepPoint& p : g.sweep.points) {
      const MfptEstimate& e = p.estimate;
      d.add_row({g.name, io::number(g.ref.Am), io::number(g.ref.Tset), io::number(g.ref.delta), io::number(g.mu),
                 io::number(p.sigma), std::to_string(e.walks), std::to_string(e.falls), std::to_string(e.capped),
                 io::number(e.mfpt), io::number(e.lo), io::number(e.hi)});
    }
  return d;
}

namespace {
nlohmann::json gaits_json(const Tradeoff& t) {
  nlohmann::json gaits = nlohmann::json::array();
  for (const TradeoffGait& g : t.gaits)
    gaits.push_back({{"gait", g.name},
                     {"Am", g.ref.Am},
                     {"Tset", g.ref.Tset},
                     {"delta", g.ref.delta},
                     {"mu", g.mu},
                     {"summary", summary(g.sweep)}});
  return gaits;
}
}  // namespace

nlohmann::json sidecar(const Tradeoff& t) {
  nlohmann::json j = sweep_config_json(t.config.sweep);
  j["study"] = "mfpt-tradeoff";
  j["R"] = t.config.sweep.model.params.R;
  j["sigmas"] = t.config.sigmas;
  j["gaits"] = gaits_json(t);
  j["optimiser"] = {{"starts", t.config.optimum_starts},
                    {"family", "eq4"},
                    {"scuffing", "ends-step"},
                    {"limits", "analysis::GaitLimits defaults (as paper/extra/optimize.toml)"}};
  return j;
}

nlohmann::json summary(const Tradeoff& t) {
  return {{"tradeoff", gaits_json(t)}, {"tradeoff_summary", {{"least_mu_falls_sooner", t.least_mu_falls_sooner}}}};
}

}  // namespace kneewalk::study::mfpt
