#include "analysis/gait.hpp"

#include <cmath>

namespace kneewalk::analysis {

MapStep poincare_map(const sim::Walker& w, const Vec3& section_state) {
  MapStep m;
  m.step = w.step(sim::from_section(section_state));
  if (m.step.outcome == sim::Outcome::Walked) m.next = sim::to_section(m.step.next);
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

GaitFixedPoint find_gait(const sim::Walker& w, const Vec3& guess, const NewtonOptions& opt) {
  GaitFixedPoint g;
  sim::SimOptions precise_opt = w.options();
  precise_opt.tol.abs = precise_opt.tol.rel = kNewtonTolerance;
  precise_opt.measure_work = false;
  const sim::Walker precise(w.params(), w.reference(), precise_opt);
  auto P = [&precise](const Vec3& x) { return poincare_map(precise, x).next; };
  const MapStep first = poincare_map(w, guess);
  if (!first.next) {
    g.failure = first.step.outcome;
    g.step = first.step;
    return g;
  }
  g.fp = newton_fixed_point<3>(P, guess, opt);
  if (!g.fp.converged) {
    g.failure = poincare_map(precise, g.fp.x).step.outcome;
    return g;
  }
  sim::SimOptions measured = precise_opt;
  measured.measure_work = true;
  g.step = sim::Walker(w.params(), w.reference(), measured).step(sim::from_section(g.fp.x));
  return g;
}

GaitFixedPoint settle_and_find_gait(const sim::Walker& w, const Vec3& start, int steps,
                                    const NewtonOptions& opt) {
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

}  // namespace kneewalk::analysis
