// Beyond the paper : the knee reference of least specific resistance, eq. (4)'s family
// and the Bézier one, the Pareto front of μ against V̄ and the optimal gait's time history.
// Datasets: <id> (the flexions beside eq. (4)'s nominal and Fig. 9's optimum),
// <id>_gait (Fig. 10's columns), <id>_pareto; the sidecar of <id> carries the table; <id>.csv is the make target.
#include <nlohmann/json.hpp>

#include "compute/figure_data.hpp"
#include "io/dataset.hpp"
#include "study/optimize.hpp"

namespace kneewalk::figures {

namespace {

study::optimize::Config config(const Spec& spec, const DataOptions& o) {
  study::optimize::Config c;
  c.model.params = spec.biped();
  c.model.ref = spec.reference();
  c.starts = spec.integer("optimize.starts", c.starts);
  c.seed = static_cast<unsigned long>(spec.integer("optimize.seed", static_cast<int>(c.seed)));
  c.limits.max_torque = spec.number("optimize.max_torque", c.limits.max_torque);
  c.limits.max_multiplier = spec.number("optimize.max_multiplier", c.limits.max_multiplier);
  c.limits.min_clearance = spec.number("optimize.min_clearance", c.limits.min_clearance);
  c.limits.settle_margin = spec.number("optimize.settle_margin", c.limits.settle_margin);
  c.shape_size = spec.integer("optimize.shape_size", c.shape_size);
  c.pareto_speeds = spec.numbers("optimize.pareto");
  c.threads = o.threads;
  return c;
}

}  // namespace

void optimize_data(const Spec& spec, const std::string& dir, const DataOptions& o) {
  study::optimize::ComparisonConfig cc;
  cc.eq4 = config(spec, o);
  cc.gait_steps = spec.integer("history.steps", cc.gait_steps);
  cc.gait_rate = spec.number("history.rate", cc.gait_rate);
  cc.profile_t_end = spec.number("plot.t_end", cc.profile_t_end);
  cc.profile_samples = spec.integer("plot.samples", cc.profile_samples);
  const study::optimize::Comparison r = study::optimize::compare(cc);
  nlohmann::json meta = study::optimize::sidecar(r);
  meta["figure"] = spec.id();
  io::write_dataset(dataset_path(dir, spec.id()), study::optimize::to_profile_dataset(r), meta);

  nlohmann::json gait_meta = study::optimize::gait_sidecar(r);
  gait_meta["figure"] = spec.id();
  io::write_dataset(dataset_path(dir, spec.id(), "_gait"), study::optimize::to_gait_dataset(r), gait_meta);
  nlohmann::json pareto_meta = study::optimize::pareto_sidecar(r);
  pareto_meta["figure"] = spec.id();
  io::write_dataset(dataset_path(dir, spec.id(), "_pareto"), study::optimize::to_pareto_dataset(r.eq4), pareto_meta);
}

}  // namespace kneewalk::figures
