// Rough ground (paper/extra/gsn.toml and mfpt.toml): the gait sensitivity norm along
// the A_m and δ families, and the mean first-passage time versus the terrain's σ.
#include <cmath>
#include <nlohmann/json.hpp>

#include "compute/figure_data.hpp"
#include "study/optimize.hpp"
#include "study/gsn.hpp"
#include "study/mfpt.hpp"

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
  study::gsn::FamiliesConfig c;
  c.model = walker_inputs(spec);
  c.radii = spec.numbers("gsn.radii");
  c.Am = spec.numbers("gsn.Am");
  c.delta = spec.numbers("gsn.delta");
  // The linear prediction checked by a walk on random ground at the spec's own gait.
  c.check.sigma = spec.number("gsn.check_sigma", 1e-3);
  c.check.walks = spec.integer("gsn.check_walks", 50);
  c.check.steps = spec.integer("gsn.check_steps", 2000);
  c.check.seed = static_cast<std::uint64_t>(spec.integer("gsn.check_seed", 1));
  c.threads = opt.threads;
  const study::gsn::Families r = study::gsn::run(c);
  io::write_dataset(dataset_path(dir, spec.id()), study::gsn::to_dataset(r), study::gsn::sidecar(r));
}

namespace {
const analysis::GaitPoint* optimum_of(const study::optimize::Result& r) {
  const study::optimize::Best& b = r.slsqp.run >= 0 ? r.slsqp : r.cobyla;  // as the optimize extra
  return b.run >= 0 ? &*r.runs[static_cast<std::size_t>(b.run)].optimum.best : nullptr;
}
}  // namespace

void mfpt_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  study::mfpt::SweepConfig c;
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
  const study::mfpt::Sweep s = study::mfpt::run(c, opt.progress);
  nlohmann::json meta = study::mfpt::sidecar(s);
  // The chain's mesh refinement at one (R, σ), beside that point's Monte Carlo.
  study::mfpt::ConvergenceConfig conv;
  conv.model = c.model;
  conv.model.params.R = spec.number("mfpt.convergence_R", 0.5);
  conv.sigma = spec.number("mfpt.convergence_sigma", 0.002);
  for (const double n : spec.numbers("mfpt.convergence_res")) conv.res.push_back(static_cast<int>(std::lround(n)));
  conv.markov = c.markov;
  meta["markov_convergence"] = study::mfpt::sidecar(study::mfpt::run(conv));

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
    study::mfpt::SweepConfig t = c;
    t.model.params.R = oc.model.params.R;
    t.model.ref = g.ref;
    t.radii = {oc.model.params.R};
    t.sigmas = spec.numbers("mfpt.tradeoff_sigmas");
    t.with_markov = false;
    const study::mfpt::Sweep ts = study::mfpt::run(t, opt.progress);
    const io::Dataset rows = study::mfpt::to_dataset(ts);
    for (std::size_t r = 0; r < rows.rows(); ++r)
      trade.add_row({g.name, io::number(g.ref.Am), io::number(g.ref.Tset), io::number(g.ref.delta), io::number(g.mu),
                     rows.cell(r, 1), rows.cell(r, 2), rows.cell(r, 3), rows.cell(r, 4), rows.cell(r, 5),
                     rows.cell(r, 6), rows.cell(r, 7)});
    tmeta.push_back({{"gait", g.name},
                     {"Am", g.ref.Am},
                     {"Tset", g.ref.Tset},
                     {"delta", g.ref.delta},
                     {"mu", g.mu},
                     {"summary", study::mfpt::summary(ts)}});
  }
  nlohmann::json trade_meta = study::mfpt::sidecar(s);
  trade_meta.erase("summary");  // the trade-off's gaits carry their own
  trade_meta["study"] = "mfpt-tradeoff";
  trade_meta["R"] = oc.model.params.R;
  trade_meta["sigmas"] = spec.numbers("mfpt.tradeoff_sigmas");
  trade_meta["gaits"] = tmeta;
  trade_meta["optimiser"] = {{"starts", oc.starts},
                             {"family", "eq4"},
                             {"scuffing", "ends-step"},
                             {"limits", "analysis::GaitLimits defaults (as paper/extra/optimize.toml)"}};
  meta["tradeoff"] = tmeta;
  // Whether the least-μ gait's MFPT lies below the nominal one's at every σ (the upper end of
  // its 95 % interval below the nominal's lower end).
  bool sooner = true;
  const auto& nominal_rows = tmeta[0]["summary"]["rows"];
  const auto& optimal_rows = tmeta[1]["summary"]["rows"];
  for (std::size_t r = 0; r < nominal_rows.size(); ++r)
    sooner = sooner && !optimal_rows[r]["hi"].is_null() &&
             optimal_rows[r]["hi"].get<double>() < nominal_rows[r]["lo"].get<double>();
  meta["tradeoff_summary"] = {{"least_mu_falls_sooner", sooner}};
  io::write_dataset(dataset_path(dir, spec.id(), "_tradeoff"), trade, trade_meta);
  io::write_dataset(dataset_path(dir, spec.id()), study::mfpt::to_dataset(s), meta);
}

}  // namespace kneewalk::figures
