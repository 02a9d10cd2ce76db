#include "analysis/gait.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace kneewalk::analysis {

MapStep poincare_map(const sim::Walker& w, const Vec3& section_state) {
  return poincare_map(w, w.options(), section_state);
}

MapStep poincare_map(const sim::Walker& w, const sim::SimOptions& opt, const Vec3& section_state) {
  MapStep m;
  m.step = w.step(opt, sim::from_section(section_state));
  if (m.step.outcome == sim::Outcome::Walked) m.next = sim::to_section(m.step.next);
  return m;
}

MapSensitivity poincare_map_with_sensitivity(const sim::Walker& w, const Vec3& section_state, bool parameters) {
  return poincare_map_with_sensitivity(w, w.options(), section_state, parameters);
}

MapSensitivity poincare_map_with_sensitivity(const sim::Walker& w, const sim::SimOptions& opt,
                                             const Vec3& section_state, bool parameters) {
  MapSensitivity m;
  m.map.step = w.step_with_sensitivity(opt, section_state, parameters, m.d);
  if (m.map.step.outcome == sim::Outcome::Walked) m.map.next = sim::to_section(m.map.step.next);
  return m;
}

GaitDescriptors describe(const BipedParams& p, const sim::StepResult& s) {
  GaitDescriptors d;
  d.step_period = s.duration;
  d.step_length = s.hip_advance;
  d.speed = s.duration > 0.0 ? s.hip_advance / s.duration : 0.0;
  const double mean_power = s.duration > 0.0 ? s.knee_work / s.duration : 0.0;
  d.specific_resistance = d.speed > 0.0 ? mean_power / (p.total_mass() * p.g * d.speed) : 0.0;
  d.clearance = s.midswing_clearance.value_or(s.min_clearance);
  d.min_clearance = s.min_clearance;
  d.knee_work = s.knee_work;
  d.impact_loss = s.impact_loss;
  d.scuffed = s.scuffed;
  return d;
}

sim::SimOptions newton_options(const sim::Walker& w, bool measure_work) {
  sim::SimOptions o = w.options();
  o.tol.abs = o.tol.rel = kNewtonTolerance;
  o.measure_work = measure_work;
  return o;
}

GaitFixedPoint find_gait(const sim::Walker& w, const Vec3& guess, const NewtonOptions& opt) {
  GaitFixedPoint g;
  const sim::SimOptions precise = newton_options(w);
  auto PJ = [&w, &precise](const Vec3& x) -> std::optional<MapValue<3>> {
    const MapSensitivity m = poincare_map_with_sensitivity(w, precise, x, false);
    if (!m.map.next) return std::nullopt;
    return MapValue<3>{*m.map.next, m.d.next};
  };
  const MapStep first = poincare_map(w, guess);
  if (!first.next) {
    g.failure = first.step.outcome;
    g.step = first.step;
    return g;
  }
  g.fp = newton_fixed_point_exact<3>(PJ, guess, opt);
  if (!g.fp.converged) {
    g.failure = poincare_map(w, precise, g.fp.x).step.outcome;
    return g;
  }
  g.step = w.step(newton_options(w, true), sim::from_section(g.fp.x));
  return g;
}

std::optional<GaitSensitivities> gait_sensitivities(const sim::Walker& w, const GaitFixedPoint& g) {
  if (!g.fp.converged) return std::nullopt;
  const MapSensitivity m = poincare_map_with_sensitivity(w, newton_options(w, true), g.fp.x, true);
  if (!m.map.next) return std::nullopt;
  const sim::StepSensitivity& d = m.d;
  const Eigen::Matrix3d Ps = d.next.leftCols<3>(), Pp = d.next.rightCols<3>();
  GaitSensitivities out;
  out.fixed_point = (Eigen::Matrix3d::Identity() - Ps).fullPivLu().solve(Pp);
  auto along = [&](const Eigen::RowVectorXd& dq) -> Eigen::RowVector3d {
    return dq.tail<3>() + dq.head<3>() * out.fixed_point;
  };
  const sim::StepResult& s = m.map.step;
  const double T = s.duration, L = s.hip_advance, W = s.knee_work;
  const double weight = w.params().total_mass() * w.params().g;
  const double V = L / T, mu = W / (weight * L);  // describe(): μ = (W/T) / (M_g g V̄)
  out.step_period = along(d.duration);
  out.step_length = along(d.hip_advance);
  out.speed = (out.step_length - V * out.step_period) / T;
  out.specific_resistance = along(d.knee_work) / (weight * L) - mu * out.step_length / L;
  out.clearance = along(s.midswing_clearance ? d.midswing_clearance : d.min_clearance);
  return out;
}

GaitFixedPoint settle_and_find_gait(const sim::Walker& w, const Vec3& start, int steps, const NewtonOptions& opt) {
  Vec3 x = start;
  for (int i = 0; i < steps; ++i) {
    const MapStep m = poincare_map(w, x);
    if (!m.next) {
      GaitFixedPoint g;
      g.failure = m.step.outcome;
      g.step = m.step;
      return g;
    }
    x = *m.next;
  }
  return find_gait(w, x, opt);
}

GaitFixedPoint locate_gait(const sim::Walker& w, const Vec3& guess, int settle) {
  GaitFixedPoint g = find_gait(w, guess);
  if (!g.fp.converged) g = settle_and_find_gait(w, guess, settle);
  return g;
}

nlohmann::json gait_json(const GaitFixedPoint& g, const GaitDescriptors& d, const GaitSensitivities* sens) {
  const sim::JointState s = sim::from_section(g.fp.x);
  nlohmann::json j;
  j["state"] = {s.th[0], s.th[1], s.th[2], s.dth[0], s.dth[1], s.dth[2]};
  nlohmann::json moduli = nlohmann::json::array(), complex = nlohmann::json::array();
  for (auto m : g.fp.multipliers) {
    moduli.push_back(std::abs(m));
    complex.push_back({m.real(), m.imag()});
  }
  j["multipliers"] = complex;
  j["multiplier_moduli"] = moduli;
  j["stable"] = g.fp.stable();
  j["step_period"] = d.step_period;
  j["step_length"] = d.step_length;
  j["speed"] = d.speed;
  j["specific_resistance"] = d.specific_resistance;
  j["clearance"] = d.clearance;
  j["min_clearance"] = d.min_clearance;
  j["scuffed"] = d.scuffed;
  j["knee_work"] = d.knee_work;
  j["impact_loss"] = d.impact_loss;
  j["newton_iterations"] = g.fp.iterations;
  j["residual"] = g.fp.residual;
  if (sens) {
    auto row = [](const Eigen::RowVector3d& r) { return std::vector<double>{r[0], r[1], r[2]}; };
    // d/d(Am, Tset, delta) along the gait; the fixed point's rows are th1, dth1, dth2.
    nlohmann::json js;
    js["parameters"] = {"Am", "Tset", "delta"};
    js["fixed_point"] = {row(sens->fixed_point.row(0)), row(sens->fixed_point.row(1)), row(sens->fixed_point.row(2))};
    js["step_period"] = row(sens->step_period);
    js["step_length"] = row(sens->step_length);
    js["speed"] = row(sens->speed);
    js["specific_resistance"] = row(sens->specific_resistance);
    js["clearance"] = row(sens->clearance);
    j["sensitivities"] = js;
  }
  return j;
}

}  // namespace kneewalk::analysis
