// Figs. 6–8: energy pumping of Section 4's double pendulum.
#include "figures/figure_data.hpp"
#include "io/dataset.hpp"
#include "sim/double_pendulum.hpp"

namespace kneewalk::figures {

void double_pendulum_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const KneedBiped model(spec.biped());
  const ReferenceParams ref = spec.reference();
  const double t_end = spec.number("simulation.t_end");
  const sim::PendulumRun run = sim::simulate_double_pendulum(model, ref, spec.number("simulation.theta0"), t_end,
                                                             spec.number("simulation.dt"));
  io::Dataset d({"t", "theta2", "theta3", "dtheta2", "dtheta3", "energy", "torque", "pivot_to_com", "flexion"});
  // Energy at the end of bending (peak flexion) separates the rise from the fall.
  const double t_peak = ref.delta + (ref.Tset - ref.delta) / 2;
  double e_peak = run.energy_start;
  for (const auto& s : run.samples) {
    d.add_row({io::number(s.t), io::number(s.th2), io::number(s.th3), io::number(s.dth2), io::number(s.dth3),
               io::number(s.energy), io::number(s.torque), io::number(s.pivot_to_com), io::number(s.th3 - s.th2)});
    if (s.t <= t_peak + 1e-12) e_peak = s.energy;
  }
  const nlohmann::json meta{{"figure", spec.id()},
                            {"model", io::to_json(model.params())},
                            {"reference", io::to_json(ref)},
                            {"theta0", spec.number("simulation.theta0")},
                            {"energy_start", run.energy_start},
                            {"energy_peak_flexion", e_peak},
                            {"energy_rise_bending", e_peak - run.energy_start},
                            {"energy_change_stretching", run.energy_at_lock - e_peak},
                            {"energy_at_lock", run.energy_at_lock},
                            {"knee_lock_loss", run.knee_lock_loss},
                            {"energy_end", run.energy_end},
                            {"energy_gain", run.energy_end - run.energy_start}};
  io::write_dataset(dir + "/" + spec.id() + ".csv", d, meta);
}

}  // namespace kneewalk::figures
