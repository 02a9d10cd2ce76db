#include "sim/telescopic_walker.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/hybrid_step.hpp"

namespace kneewalk::sim {

TelescopicWalker::TelescopicWalker(const TelescopicParams& p, const TelescopicReference& ref, const SimOptions& opt)
    : p_(p), ref_(ref), opt_(opt) {
  p_.validate();
  ref_.validate();
  if (ref_.Am >= p_.b1) throw ParameterError("telescopic Am must be below b1 (the mass would pass the hip)");
}

namespace {

TelescopicState joint(const TelescopicSystem::State& y) { return {{y[0], y[1]}, {y[2], y[3]}}; }

}  // namespace

void TelescopicSystem::flow(const State& y, State& dy, double t) const {
  const LegReference b = leg_reference(p_, ref_, t);
  const TelescopicMotion m = telescopic_motion(p_, {y[0], y[1]}, {y[2], y[3]}, b);
  const double P = m.u * b.db;
  dy = {y[2], y[3], m.ddth[0], m.ddth[1], P, b.db < 0 ? P : 0.0};
}

double TelescopicSystem::clearance_rate(double t, const State& y) const {
  const LegReference b = leg_reference(p_, ref_, t);
  // z = l cos θ1 − (l − b1 + b2) cos θ2
  return -p_.l * std::sin(y[0]) * y[2] + (p_.l - p_.b1 + b.b) * std::sin(y[1]) * y[3] - b.db * std::cos(y[1]);
}

std::array<double, TelescopicSystem::witness_specs.size()> TelescopicSystem::witnesses(double t, const State& y) const {
  const double b2 = leg_reference(p_, ref_, t).b;
  return {telescopic_clearance(p_, {y[0], y[1]}, b2), y[2], std::numbers::pi / 2 - std::abs(y[0]),
          clearance_rate(t, y)};
}

bool TelescopicSystem::on_event(int which, double t, const State& y, Record& rec) const {
  TelescopicStep& r = rec.step;
  const double b2 = leg_reference(p_, ref_, t).b;
  switch (which) {
    case kTouchdown: {
      const std::optional<Outcome> end =
          touchdown_outcome(telescopic_swing_lead(p_, {y[0], y[1]}, b2) > 0.0, t, ref_.Tset, opt_);
      if (end) r.outcome = *end;
      return end.has_value();
    }
    case kDip: r.min_clearance = std::min(r.min_clearance, telescopic_clearance(p_, {y[0], y[1]}, b2)); return false;
    case kTurnBack: r.outcome = Outcome::SteppedBack; return true;
    default: r.outcome = Outcome::Fell; return true;
  }
}

std::array<double, 2> TelescopicSystem::breaks() const {
  const double t_max = opt_.max_step_time;
  return {std::min(ref_.Tset, t_max), t_max};
}

TelescopicSystem::Record TelescopicSystem::open(const TelescopicState& start) const {
  Record rec;
  TelescopicStep& r = rec.step;
  r.start = r.before_impact = start;
  r.min_clearance = std::numeric_limits<double>::infinity();
  r.energy_start = telescopic_energy(p_, start.th, start.dth, leg_reference(p_, ref_, 0.0));
  return rec;
}

bool TelescopicSystem::refuse(const TelescopicState& start, Record& rec) const {
  if (start.dth[0] > 0.0) return false;
  rec.step.outcome = Outcome::SteppedBack;
  return true;
}

TelescopicSystem::State TelescopicSystem::initial_state(const TelescopicState& start) const {
  return {start.th[0], start.th[1], start.dth[0], start.dth[1], 0.0, 0.0};
}

TelescopicSample TelescopicSystem::sample(double t, const State& s, double x_foot) const {
  TelescopicSample smp;
  smp.state = joint(s);
  smp.b = leg_reference(p_, ref_, t);
  smp.x_foot = x_foot;
  smp.force = telescopic_motion(p_, smp.state.th, smp.state.dth, smp.b).u;
  smp.energy = telescopic_energy(p_, smp.state.th, smp.state.dth, smp.b);
  smp.clearance = telescopic_clearance(p_, smp.state.th, smp.b.b);
  return smp;
}

void TelescopicSystem::close(const TelescopicState& start, double x_foot, const SegmentEnd<State>& end,
                             Record& rec) const {
  TelescopicStep& r = rec.step;
  const State& y = end.y;
  r.before_impact = joint(y);
  r.pumping_work = y[4];
  r.shortening_work = y[5];
  if (!std::isfinite(r.min_clearance)) r.min_clearance = 0.0;
  const LegReference b = leg_reference(p_, ref_, end.t);
  r.energy_before_impact = telescopic_energy(p_, r.before_impact.th, r.before_impact.dth, b);
  const TelescopicKinematics k0 = telescopic_kinematics(p_, start.th, p_.b1, x_foot);
  const TelescopicKinematics k1 = telescopic_kinematics(p_, r.before_impact.th, b.b, x_foot);
  r.step_length = k1.hip.x - k0.hip.x;
}

TelescopicHeelStrike TelescopicSystem::heel_strike(const TelescopicState& before, double x_foot) const {
  return telescopic_heel_strike(p_, before.th, before.dth, x_foot);
}

void TelescopicSystem::land(double x_foot, const SegmentEnd<State>&, Record& rec) const {
  TelescopicStep& r = rec.step;
  const TelescopicHeelStrike hs = heel_strike(r.before_impact, x_foot);
  r.next = {hs.th, hs.dth};
  r.x_foot_next = hs.x_foot;
  r.impact_loss = telescopic_extended_kinetic_energy(p_, hs.q, hs.dq_minus) -
                  telescopic_extended_kinetic_energy(p_, hs.q, hs.dq_plus);
}

TelescopicStep TelescopicWalker::step(const TelescopicState& start, double x_foot, double t0,
                                      TelescopicSampler* sampler) const {
  return walking_step(system(), start, x_foot, t0, sampler);
}

TelescopicWalk walk(const TelescopicWalker& w, const TelescopicState& start, int n, TelescopicSampler* sampler) {
  return walk_steps(w, start, n, sampler);
}

TelescopicState telescopic_from_section(const Eigen::Vector3d& s) { return {{s[0], -s[0]}, {s[1], s[2]}}; }
Eigen::Vector3d telescopic_to_section(const TelescopicState& s) { return {s.th[0], s.dth[0], s.dth[1]}; }

std::optional<Eigen::Vector3d> telescopic_map(const TelescopicWalker& w, const Eigen::Vector3d& s) {
  const TelescopicStep r = w.step(telescopic_from_section(s));
  if (r.outcome != Outcome::Walked) return std::nullopt;
  return telescopic_to_section(r.next);
}

}  // namespace kneewalk::sim
