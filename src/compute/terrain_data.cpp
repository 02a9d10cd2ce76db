// Rough ground (paper/extra/gsn.toml and mfpt.toml): the gait sensitivity norm along
// the A_m and δ families, and the mean first-passage time versus the terrain's σ.
#include <cmath>
#include <nlohmann/json.hpp>

#include "compute/figure_data.hpp"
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
  // Efficiency against robustness at this spec's R.
  const study::mfpt::TradeoffConfig tc{.sweep = c,
                                       .sigmas = spec.numbers("mfpt.tradeoff_sigmas"),
                                       .optimum_starts = spec.integer("mfpt.optimum_starts", 1)};
  const study::mfpt::Tradeoff t = study::mfpt::tradeoff(tc, opt.progress);
  meta.update(study::mfpt::summary(t));
  io::write_dataset(dataset_path(dir, spec.id(), "_tradeoff"), study::mfpt::to_dataset(t), study::mfpt::sidecar(t));
  io::write_dataset(dataset_path(dir, spec.id()), study::mfpt::to_dataset(s), meta);
}

}  // namespace kneewalk::figures
