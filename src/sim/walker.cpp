#include "sim/walker.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace kneewalk::sim {

std::string_view to_string(Outcome o) {
  switch (o) {
    case Outcome::Walked: return "walked";
    case Outcome::Fell: return "fell";
    case Outcome::SteppedBack: return "stepped-back";
    case Outcome::SettlingTimeViolated: return "settling-time-violated";
    case Outcome::Scuffed: return "scuffed";
    case Outcome::NoHeelStrike: return "no-heel-strike";
  }
  return "unknown";
}

Walker::Walker(const BipedParams& p, const ReferenceParams& ref, const SimOptions& opt)
    : model_(p), ref_(ref), opt_(opt) {
  ref_.validate();
}

namespace {

// Reduced state (θ1, θ2, θ̇1, θ̇2, W): θ3 follows the reference; W accumulates |u_K ḟ|.
using State = std::array<double, 5>;

enum Witness { kTouchdown, kPassing, kTurnBack, kFall, kDip, kWitnessCount };

struct Flow {
  const KneedBiped& model;
  const ReferenceParams& ref;
  bool measure_work;
  void operator()(const State& y, State& dy, double t) const {
    const KneeReference f = knee_reference(ref, t);
    const ConstrainedMotion m = constrained_motion(model, y[0], y[1], y[2], y[3], f);
    dy = {y[2], y[3], m.ddth1, m.ddth2, measure_work ? std::abs(m.u * f.df) : 0.0};
  }
};

JointState joint_state(const ReferenceParams& ref, const State& y, double t) {
  const KneeReference f = knee_reference(ref, t);
  return {full_angles(y[0], y[1], f.f), {y[2], y[3], y[3] + f.df}};
}

}  // namespace

StepResult Walker::step(const JointState& start, double x_foot, double t0, Sampler* sampler) const {
  StepResult r;
  r.start = start;
  r.before_impact = start;
  r.min_clearance = std::numeric_limits<double>::infinity();
  const Flow flow{model_, ref_, opt_.measure_work};

  auto witness = [this](double t, const State& y) {
    const JointState js = joint_state(ref_, y, t);
    return std::array<double, kWitnessCount>{clearance(model_, js.th), swing_foot_lead(model_, js.th),
                                             y[2], M_PI / 2 - std::abs(y[0]),
                                             clearance_rate(model_, js.th, js.dth)};
  };
  // kDip: the clearance rate turning positive marks a local minimum of the swing-foot height.
  const std::array<Crossing, kWitnessCount> dirs{Crossing::Down, Crossing::Up, Crossing::Down,
                                                 Crossing::Down, Crossing::Up};

  auto on_event = [&](int which, double t, const State& y) {
    const JointState js = joint_state(ref_, y, t);
    switch (which) {
      case kTouchdown:
        if (swing_foot_lead(model_, js.th) > 0.0) {
          r.outcome = t < ref_.Tset ? Outcome::SettlingTimeViolated : Outcome::Walked;
          return true;
        }
        r.scuffed = true;
        if (opt_.scuff_ends_step) {
          r.outcome = Outcome::Scuffed;
          return true;
        }
        return false;
      case kPassing:
        if (!r.midswing_clearance) r.midswing_clearance = clearance(model_, js.th);
        return false;
      case kDip:
        r.min_clearance = std::min(r.min_clearance, clearance(model_, js.th));
        return false;
      case kTurnBack:
        r.outcome = Outcome::SteppedBack;
        return true;
      default:
        r.outcome = Outcome::Fell;
        return true;
    }
  };

  auto observer = [&](double ta, double tb, auto& interp) {
    if (!sampler || !sampler->emit) return;
    while (sampler->next_t <= t0 + tb + 1e-12) {
      const double t = sampler->next_t - t0;
      if (t >= ta - 1e-12) {
        State s;
        interp(std::max(t, 0.0), s);
        const double tl = std::max(t, 0.0);
        const KneeReference f = knee_reference(ref_, tl);
        Sample smp;
        smp.t = sampler->next_t;
        smp.step = sampler->step;
        smp.phase = tl < ref_.Tset ? 1 : 2;
        smp.state = joint_state(ref_, s, tl);
        smp.x_foot = x_foot;
        smp.torque = constrained_motion(model_, s[0], s[1], s[2], s[3], f).u;
        smp.energy = total_energy(model_, smp.state.th, smp.state.dth);
        smp.clearance = clearance(model_, smp.state.th);
        sampler->emit(smp);
      }
      sampler->next_t += sampler->dt;
    }
  };

  if (!(start.dth[0] > 0.0)) {
    r.outcome = Outcome::SteppedBack;
    return r;
  }
  // A trailing foot that cannot rise scuffs at once (its witness starts at zero).
  if (clearance_rate(model_, start.th, start.dth) < 0.0 && clearance(model_, start.th) <= 1e-12) {
    r.scuffed = true;
    if (opt_.scuff_ends_step) {
      r.outcome = Outcome::Scuffed;
      return r;
    }
  }

  // Integrate piecewise so that the integrator never steps across the kinks of f''' at δ and T_set.
  const double t_max = opt_.max_step_time;
  const std::array<double, 3> bounds{std::min(ref_.delta, t_max), std::min(ref_.Tset, t_max), t_max};
  State y{start.th[0], start.th[1], start.dth[0], start.dth[1], 0.0};
  double t = 0.0;
  bool ended = false;
  for (double t_end : bounds) {
    if (t_end <= t) continue;
    const SegmentEnd<State> seg =
        integrate_segment(flow, y, t, t_end, witness, dirs, on_event, observer, opt_.tol);
    y = seg.y;
    t = seg.t;
    if (seg.event >= 0) {
      ended = true;
      break;
    }
    if (t_end == ref_.Tset) {
      // Knee lock, eq. (18). The reference arrives with zero relative velocity, so this is the
      // identity up to rounding; the loss is recorded to show it.
      const JointState js = joint_state(ref_, y, t);
      const Vec3 after = knee_impact(model_, js.th, js.dth);
      r.knee_lock_loss =
          kinetic_energy(model_, js.th, js.dth) - kinetic_energy(model_, js.th, after);
      y[2] = after[0];
      y[3] = after[1];
    }
  }
  if (!ended) r.outcome = Outcome::NoHeelStrike;
  r.duration = t;
  r.knee_work = y[4];
  r.before_impact = joint_state(ref_, y, t);
  if (!std::isfinite(r.min_clearance)) r.min_clearance = r.midswing_clearance.value_or(0.0);
  const Kinematics k0 = kinematics(model_, start.th, x_foot);
  const Kinematics k1 = kinematics(model_, r.before_impact.th, x_foot);
  r.hip_advance = k1.hip.x - k0.hip.x;
  if (r.outcome != Outcome::Walked) return r;

  const HeelStrike hs = heel_strike(model_, r.before_impact.th, r.before_impact.dth, x_foot);
  r.next = {hs.th, hs.dth};
  r.x_foot_next = hs.x_foot;
  r.impact_loss = extended_kinetic_energy(model_, hs.before.q, hs.before.dq) -
                  extended_kinetic_energy(model_, hs.after.q, hs.after.dq);
  return r;
}

WalkResult walk(const Walker& w, const JointState& start, int n, Sampler* sampler) {
  WalkResult out;
  JointState s = start;
  double x_foot = 0.0, t = 0.0;
  for (int i = 0; i < n; ++i) {
    if (sampler) sampler->step = i;
    StepResult r = w.step(s, x_foot, t, sampler);
    t += r.duration;
    out.steps.push_back(r);
    if (r.outcome != Outcome::Walked) {
      out.outcome = r.outcome;
      break;
    }
    s = r.next;
    x_foot = r.x_foot_next;
  }
  out.end_time = t;
  return out;
}

JointState from_section(const Vec3& s) {
  return {{s[0], -s[0], -s[0]}, {s[1], s[2], s[2]}};
}

Vec3 to_section(const JointState& j) { return {j.th[0], j.dth[0], j.dth[1]}; }

}  // namespace kneewalk::sim
