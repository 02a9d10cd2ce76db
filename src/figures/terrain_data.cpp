// Rough ground (paper/extra/gsn.toml and mfpt.toml): the gait sensitivity norm along
// the A_m and δ families, and the mean first-passage time versus the terrain's σ.
#include <cmath>
#include <nlohmann/json.hpp>

#include "figures/figure_data.hpp"
#include "study/optimize.hpp"
#include "study/terrain.hpp"

namespace kneewalk::figures {

namespace {
sim::WalkerInputs walker_inputs(const Spec& spec) {
  sim::WalkerInputs in;
  in.params = spec.biped();
  in.ref = spec.reference();
  in.scuffing = sim::Scuffing::Ignored;  // as Sections 6.2–6.3
  return in;
}
}  // namespace

void gsn_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  study::terrain::GsnConfig c;
  c.model = walker_inputs(spec);
  c.radii = spec.numbers("gsn.radii");
  c.Am = spec.numbers("gsn.Am");
  c.delta = spec.numbers("gsn.delta");
  c.threads = opt.threads;
  nlohmann::json meta = study::terrain::gsn_meta(c);
  // The linear prediction checked by a walk on random ground at the spec's own gait.
  const double sigma = spec.number("gsn.check_sigma", 1e-3);
  const int walks = spec.integer("gsn.check_walks", 50);
  const int steps = spec.integer("gsn.check_steps", 2000);
  const auto seed = static_cast<std::uint64_t>(spec.integer("gsn.check_seed", 1));
  const study::terrain::VarianceCheck v = study::terrain::variance_check(c.model, sigma, walks, steps, seed, opt.threads);
  nlohmann::json check = study::terrain::variance_check_json(v, sigma, seed);
  check["R"] = c.model.params.R;
  meta["variance_check"] = check;
  const auto g = study::terrain::terrain_gait(c.model, analysis::paper_fixed_point());
  if (g) meta["nominal"] = {{"gsn_h", g->gsn.norm[0]}, {"gsn_v", g->gsn.norm[1]}};
  io::write_dataset(dir + "/" + spec.id() + ".csv", study::terrain::gsn_run(c), meta);
}

namespace {
const analysis::GaitPoint* optimum_of(const study::optimize::Result& r) {
  const study::optimize::Best& b = r.slsqp.run >= 0 ? r.slsqp : r.cobyla;  // as the optimize extra
  return b.run >= 0 ? &*r.runs[static_cast<std::size_t>(b.run)].optimum.best : nullptr;
}
}  // namespace

void mfpt_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  study::terrain::MfptSweepConfig c;
  c.model = walker_inputs(spec);
  c.radii = spec.numbers("mfpt.radii");
  c.sigmas = spec.numbers("mfpt.sigmas");
  c.walks = spec.integer("mfpt.walks", c.walks);
  c.cap = spec.integer("mfpt.cap", c.cap);
  c.seed = static_cast<std::uint64_t>(spec.integer("mfpt.seed", 1));
  c.markov.res = spec.integer("mfpt.markov_res", c.markov.res);
  c.markov.nodes = spec.integer("mfpt.markov_nodes", c.markov.nodes);
  c.markov.dims = spec.integer("mfpt.markov_dims", c.markov.dims);
  c.markov.span = spec.number("mfpt.markov_span", c.markov.span);
  c.markov.threads = c.threads = opt.threads;
  const study::terrain::MfptSweep s = study::terrain::mfpt_sweep(c, /*quiet=*/!opt.progress.begin);
  nlohmann::json meta = study::terrain::mfpt_sweep_meta(c);
  meta["summary"] = s.summary;
  // The chain's mesh refinement at one (R, σ), beside that point's Monte Carlo.
  sim::WalkerInputs conv = c.model;
  conv.params.R = spec.number("mfpt.convergence_R", 0.5);
  const double conv_sigma = spec.number("mfpt.convergence_sigma", 0.002);
  std::vector<int> conv_res;
  for (const double n : spec.numbers("mfpt.convergence_res")) conv_res.push_back(static_cast<int>(std::lround(n)));
  meta["markov_convergence"] = {
      {"R", conv.params.R},
      {"sigma", conv_sigma},
      {"rows", study::terrain::markov_convergence(conv, conv_sigma, conv_res, c.markov)}};

  // Efficiency against robustness: the gait of least specific resistance (the gait optimiser,
  // eq. (4) from this spec's reference, its default limits) beside this spec's gait at R = 0.5 m.
  study::optimize::Config oc;
  oc.model.params = spec.biped();
  oc.model.ref = spec.reference();
  oc.starts = spec.integer("mfpt.optimum_starts", 1);
  oc.threads = opt.threads;
  const study::optimize::Result best = study::optimize::run(oc);
  const analysis::GaitPoint* o = optimum_of(best);
  if (!o) throw std::runtime_error("mfpt: the optimiser found no feasible gait");
  struct TradeoffGait {
    std::string name;
    ReferenceParams ref;
    double mu;
  };
  const TradeoffGait gaits[] = {{"nominal", best.paper.ref, best.paper.descriptors.specific_resistance},
                                {"optimal", o->ref, o->descriptors.specific_resistance}};
  io::Dataset trade({"gait", "Am", "Tset", "delta", "mu", "sigma", "walks", "falls", "capped", "mfpt", "lo", "hi"});
  nlohmann::json tmeta = nlohmann::json::array();
  for (const TradeoffGait& g : gaits) {
    study::terrain::MfptSweepConfig t = c;
    t.model.params.R = oc.model.params.R;
    t.model.ref = g.ref;
    t.radii = {oc.model.params.R};
    t.sigmas = spec.numbers("mfpt.tradeoff_sigmas");
    t.with_markov = false;
    const study::terrain::MfptSweep ts = study::terrain::mfpt_sweep(t, /*quiet=*/!opt.progress.begin);
    for (std::size_t r = 0; r < ts.data.rows(); ++r)
      trade.add_row({g.name, io::number(g.ref.Am), io::number(g.ref.Tset), io::number(g.ref.delta), io::number(g.mu),
                     ts.data.cell(r, 1), ts.data.cell(r, 2), ts.data.cell(r, 3), ts.data.cell(r, 4), ts.data.cell(r, 5),
                     ts.data.cell(r, 6), ts.data.cell(r, 7)});
    tmeta.push_back({{"gait", g.name}, {"Am", g.ref.Am}, {"Tset", g.ref.Tset}, {"delta", g.ref.delta}, {"mu", g.mu},
                     {"summary", ts.summary}});
  }
  nlohmann::json trade_meta = study::terrain::mfpt_sweep_meta(c);
  trade_meta["study"] = "mfpt-tradeoff";
  trade_meta["R"] = oc.model.params.R;
  trade_meta["sigmas"] = spec.numbers("mfpt.tradeoff_sigmas");
  trade_meta["gaits"] = tmeta;
  trade_meta["optimiser"] = {{"starts", oc.starts}, {"family", "eq4"}, {"scuffing", "ends-step"},
                             {"limits", "analysis::GaitLimits defaults (as paper/extra/optimize.toml)"}};
  meta["tradeoff"] = tmeta;
  // Whether the least-μ gait's MFPT lies below the nominal one's at every σ (the upper end of
  // its 95 % interval below the nominal's lower end).
  bool sooner = true;
  const auto& nominal_rows = tmeta[0]["summary"]["rows"];
  const auto& optimal_rows = tmeta[1]["summary"]["rows"];
  for (std::size_t r = 0; r < nominal_rows.size(); ++r)
    sooner = sooner && !optimal_rows[r]["hi"].is_null() && optimal_rows[r]["hi"].get<double>() < nominal_rows[r]["lo"].get<double>();
  meta["tradeoff_summary"] = {{"least_mu_falls_sooner", sooner}};
  io::write_dataset(dir + "/" + spec.id() + "_tradeoff.csv", trade, trade_meta);
  io::write_dataset(dir + "/" + spec.id() + ".csv", s.data, meta);
}

}  // namespace kneewalk::figures
