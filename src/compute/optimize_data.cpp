// Beyond the paper : the knee reference of least specific resistance, eq. (4)'s family
// and the Bézier one, the Pareto front of μ against V̄ and the optimal gait's time history.
// Datasets: <id> (the flexions beside eq. (4)'s nominal and Fig. 9's optimum),
// <id>_gait (Fig. 10's columns), <id>_pareto; the sidecar of <id> carries the table; <id>.csv is the make target.
#include <cmath>
#include <nlohmann/json.hpp>

#include "compute/figure_data.hpp"
#include "io/dataset.hpp"
#include "study/optimize.hpp"
#include "study/params_json.hpp"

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
  c.threads = o.threads;
  return c;
}

// SLSQP's optimum, COBYLA's where SLSQP found none.
const study::optimize::Best& chosen(const study::optimize::Result& r) { return r.slsqp.run >= 0 ? r.slsqp : r.cobyla; }
const analysis::GaitPoint* best_point(const study::optimize::Result& r) {
  const study::optimize::Best& b = chosen(r);
  return b.run >= 0 ? &*r.runs[b.run].optimum.best : nullptr;
}

nlohmann::json table_row(const std::string& name, const analysis::GaitPoint& g, double mu0) {
  const analysis::GaitDescriptors& d = g.descriptors;
  return {{"gait", name},
          {"mu", d.specific_resistance},
          {"improvement_percent", 100.0 * (mu0 - d.specific_resistance) / mu0},
          {"speed", d.speed},
          {"period", d.step_period},
          {"multiplier", g.multiplier},
          {"clearance", d.clearance},
          {"peak_torque", g.torque}};
}

}  // namespace

void optimize_data(const Spec& spec, const std::string& dir, const DataOptions& o) {
  study::optimize::Config c = config(spec, o);
  c.pareto_speeds = spec.numbers("optimize.pareto");
  const study::optimize::Result eq4 = study::optimize::run(c);
  study::optimize::Config cs = config(spec, o);
  cs.family = analysis::Family::Bezier;
  const study::optimize::Result bezier = study::optimize::run(cs);
  const analysis::GaitPoint* e = best_point(eq4);
  const analysis::GaitPoint* b = best_point(bezier);
  if (!e || !b) throw std::runtime_error(spec.path() + ": an optimisation found no feasible gait");
  const analysis::GaitPoint& best = b->descriptors.specific_resistance < e->descriptors.specific_resistance ? *b : *e;

  // The flexions over one step of the slowest, Fig. 9's optimum at the nominal amplitude.
  const ReferenceParams nominal = c.model.ref;
  const double half = swing_half_period(c.model.params);
  const double t_end = spec.number("plot.t_end", 1.2);
  const int n = spec.integer("plot.samples", 601);
  io::Dataset profiles({"t", "fig9_optimal", "nominal", "eq4", "spline"});
  for (int i = 0; i < n; ++i) {
    const double t = t_end * i / (n - 1);
    profiles.add_row({io::number(t), io::number(t >= half / 2 && t < half ? nominal.Am : 0.0),
                      io::number(knee_reference(nominal, t).f), io::number(knee_reference(e->ref, t).f),
                      io::number(knee_reference(b->ref, t).f)});
  }
  const double mu0 = eq4.paper.descriptors.specific_resistance;
  nlohmann::json meta{
      {"figure", spec.id()},
      {"model", study::to_json(c.model.params)},
      {"eq4", study::optimize::sidecar(eq4)},
      {"spline", study::optimize::sidecar(bezier)},
      {"table",
       {table_row("paper (eq. 4: A_m 1.2, T_set 0.8, δ 0.2)", eq4.paper, mu0), table_row("best eq. (4)", *e, mu0),
        table_row("best Bézier (spline)", *b, mu0)}},
      {"improvement_percent",
       {{"eq4", 100.0 * (mu0 - e->descriptors.specific_resistance) / mu0},
        {"spline", 100.0 * (mu0 - b->descriptors.specific_resistance) / mu0}}},
      {"limits_hold", chosen(eq4).verification.holds && chosen(bezier).verification.holds},
      {"spline_at_or_below_eq4", b->descriptors.specific_resistance <= e->descriptors.specific_resistance}};
  io::write_dataset(dataset_path(dir, spec.id()), profiles, meta);

  // The better optimum walked from its fixed point, sampled on the dense output (Fig. 10's columns).
  const sim::Walker w(c.model.params, best.ref, c.model.sim());
  const int steps = spec.integer("history.steps", 4);
  sim::Sampler sampler;
  sampler.dt = 1.0 / spec.number("history.rate", 500.0);
  io::Dataset gait({"t", "step", "phase", "theta1", "theta2", "theta3", "dtheta1", "dtheta2", "dtheta3", "energy",
                    "torque", "clearance", "hip_swing_com", "knee_angle"});
  sampler.emit = [&](const sim::Sample& s) {
    std::vector<std::string> row{io::number(s.t), std::to_string(s.step), std::to_string(s.phase)};
    for (int i = 0; i < 3; ++i) row.push_back(io::number(s.state.th[i]));
    for (int i = 0; i < 3; ++i) row.push_back(io::number(s.state.dth[i]));
    for (double v :
         {s.energy, s.torque, s.clearance, hip_to_swing_com(w.model(), s.state.th), s.state.th[2] - s.state.th[1]})
      row.push_back(io::number(v));
    gait.add_row(std::move(row));
  };
  const sim::WalkResult walked = sim::walk(w, sim::from_section(best.gait.fp.x), steps, &sampler);
  if (walked.outcome != sim::Outcome::Walked)
    throw std::runtime_error(spec.path() + ": the optimal gait failed: " + std::string(sim::to_string(walked.outcome)));
  io::write_dataset(dataset_path(dir, spec.id(), "_gait"), gait,
                    {{"figure", spec.id()}, {"reference", study::optimize::to_json(best, c.limits)}, {"steps", steps}});

  io::write_dataset(dataset_path(dir, spec.id(), "_pareto"), study::optimize::to_pareto_dataset(eq4),
                    {{"figure", spec.id()},
                     {"family", "eq4"},
                     {"optimum_speed", e->descriptors.speed},
                     {"optimum_mu", e->descriptors.specific_resistance}});
}

}  // namespace kneewalk::figures
