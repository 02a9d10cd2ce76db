#include "study/pendulum.hpp"

#include <nlohmann/json.hpp>

#include "model/kneed_biped.hpp"
#include "study/params_json.hpp"

namespace kneewalk::study::pendulum {

Result run(const Config& c) {
  return {c, sim::simulate_double_pendulum(KneedBiped(c.params), c.ref, c.theta0, c.t_end, c.dt)};
}

io::Dataset to_dataset(const Result& r) {
  io::Dataset d({"t", "theta2", "theta3", "dtheta2", "dtheta3", "energy", "torque", "pivot_to_com", "flexion"});
  for (const auto& s : r.run.samples)
    d.add_row({io::number(s.t), io::number(s.th2), io::number(s.th3), io::number(s.dth2), io::number(s.dth3),
               io::number(s.energy), io::number(s.torque), io::number(s.pivot_to_com), io::number(s.th3 - s.th2)});
  return d;
}

nlohmann::json sidecar(const Result& r) {
  const sim::PendulumRun& run = r.run;
  return {{"model", to_json(r.config.params)},
          {"reference", to_json(r.config.ref)},
          {"theta0", r.config.theta0},
          {"energy_start", run.energy_start},
          {"energy_at_lock", run.energy_at_lock},
          {"knee_lock_loss", run.knee_lock_loss},
          {"energy_end", run.energy_end},
          {"energy_gain", run.energy_end - run.energy_start}};
}

}  // namespace kneewalk::study::pendulum
