// Rough ground (issue 16, paper/extra/gsn.toml and mfpt.toml): the gait sensitivity norm along
// the A_m and δ families, and the mean first-passage time versus the terrain's σ.
#include "figures/figure_data.hpp"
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
  const int steps = spec.integer("gsn.check_steps", 20000);
  const auto seed = static_cast<std::uint64_t>(spec.integer("gsn.check_seed", 1));
  const study::terrain::VarianceCheck v = study::terrain::variance_check(c.model, sigma, steps, seed);
  nlohmann::json check{{"sigma", sigma}, {"steps", steps}, {"seed", seed}, {"R", c.model.params.R}};
  for (int i = 0; i < analysis::kIndicators; ++i) {
    check["simulated"].push_back(v.simulated[i]);
    check["predicted"].push_back(v.predicted[i]);
    check["ratio_simulated_to_predicted"].push_back(v.simulated[i] / v.predicted[i]);
    check["ratio_simulated_to_linear_walk"].push_back(v.simulated[i] / v.linear_walk[i]);
  }
  meta["variance_check"] = check;
  const auto g = study::terrain::terrain_gait(c.model, analysis::paper_fixed_point());
  if (g) meta["nominal"] = {{"gsn_h", g->gsn.norm[0]}, {"gsn_v", g->gsn.norm[1]}};
  io::write_dataset(dir + "/" + spec.id() + ".csv", study::terrain::gsn_run(c), meta);
}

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
  c.threads = opt.threads;
  const study::terrain::MfptSweep s = study::terrain::mfpt_sweep(c);
  nlohmann::json meta = study::terrain::mfpt_sweep_meta(c);
  meta["summary"] = s.summary;
  io::write_dataset(dir + "/" + spec.id() + ".csv", s.data, meta);
}

}  // namespace kneewalk::figures
