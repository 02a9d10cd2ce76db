#include "study/pendulum.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "model/kneed_biped.hpp"
#include "study/params_json.hpp"

namespace kneewalk::study::pendulum {

namespace {
// End of the first half cycle: the virtual telescopic pendulum of Fig. 5 (pivot to the centre of
// mass) comes to rest at the other extreme of its swing, its angle φ turning back from falling.
// The thigh alone reverses earlier, pushed by the knee. The samples' spacing bounds the error.
double half_cycle_time(const BipedParams& p, const sim::PendulumRun& run) {
  auto phi = [&](const sim::PendulumSample& s) {
    const double x = p.m2 * p.r2 * std::sin(s.th2) + p.m3 * (p.a2 * std::sin(s.th2) + p.r3 * std::sin(s.th3));
    const double z = p.m2 * p.r2 * std::cos(s.th2) + p.m3 * (p.a2 * std::cos(s.th2) + p.r3 * std::cos(s.th3));
    return std::atan2(x, z);
  };
  bool falling = false;
  for (std::size_t i = 1; i < run.samples.size(); ++i) {
    const double d = phi(run.samples[i]) - phi(run.samples[i - 1]);
    if (d < 0.0)
      falling = true;
    else if (falling)
      return run.samples[i - 1].t;
  }
  return INFINITY;
}
}  // namespace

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

EnergyReadings energy_readings(const EnergyReadingsConfig& c, const Result& r) {
  const ReferenceParams& ref = r.config.ref;
  const sim::PendulumRun& run = r.run;
  // Energy at the end of bending (peak flexion) separates the rise from the fall.
  const double t_peak = ref.delta + (ref.Tset - ref.delta) / 2;
  double e_peak = run.energy_start, d_start = run.samples.front().pivot_to_com, d_peak = d_start;
  for (const auto& s : run.samples)
    if (s.t <= t_peak + 1e-12) e_peak = s.energy, d_peak = s.pivot_to_com;
  // "The joint is actuated during only the first half of cycle": does T_set come before the
  // pendulum reaches the other extreme? And how the cycle's gain depends on the assumed T_set.
  const double half = half_cycle_time(r.config.params, run);
  EnergyReadings e{.energy_peak_flexion = e_peak,
                   .energy_rise_bending = e_peak - run.energy_start,
                   .energy_change_stretching = run.energy_at_lock - e_peak,
                   .pivot_to_com_change_bending = d_peak - d_start,
                   .half_cycle_time = half,
                   .actuated_within_first_half = ref.Tset <= half,
                   .Tset_sensitivity = {}};
  for (double tset : c.sensitivity_Tset) {
    Config cx = r.config;
    cx.ref.Tset = tset;
    cx.t_end = std::max(r.config.t_end, tset + 0.1);
    const sim::PendulumRun x = pendulum::run(cx).run;
    const double h = half_cycle_time(cx.params, x);
    e.Tset_sensitivity.push_back({tset, x.energy_end - x.energy_start, h, tset <= h});
  }
  return e;
}

nlohmann::json sidecar(const EnergyReadings& e) {
  nlohmann::json sensitivity = nlohmann::json::array();
  for (const TsetReading& t : e.Tset_sensitivity)
    sensitivity.push_back({{"Tset", t.Tset},
                           {"energy_gain", t.energy_gain},
                           {"half_cycle", t.half_cycle},
                           {"within_first_half", t.within_first_half}});
  return {{"energy_peak_flexion", e.energy_peak_flexion},
          {"energy_rise_bending", e.energy_rise_bending},
          {"energy_change_stretching", e.energy_change_stretching},
          {"pivot_to_com_change_bending", e.pivot_to_com_change_bending},
          {"half_cycle_time", e.half_cycle_time},
          {"actuated_within_first_half", e.actuated_within_first_half},
          {"Tset_sensitivity", sensitivity}};
}

}  // namespace kneewalk::study::pendulum
