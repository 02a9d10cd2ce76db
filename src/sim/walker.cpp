#include "sim/walker.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace kneewalk::sim {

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
      case kTouchdown: {
        const bool ahead = swing_foot_lead(model_, js.th) > 0.0;
        r.scuffed = r.scuffed || !ahead;
        const std::optional<Outcome> end = touchdown_outcome(ahead, t, ref_.Tset, opt_);
        if (end) r.outcome = *end;
        return end.has_value();
      }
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
    sample_piece(sampler, t0, ta, tb, [&](double t) {
      State s;
      interp(t, s);
      const KneeReference f = knee_reference(ref_, t);
      Sample smp;
      smp.phase = t < ref_.Tset ? 1 : 2;
      smp.state = joint_state(ref_, s, t);
      smp.x_foot = x_foot;
      smp.torque = constrained_motion(model_, s[0], s[1], s[2], s[3], f).u;
      smp.energy = total_energy(model_, smp.state.th, smp.state.dth);
      smp.clearance = clearance(model_, smp.state.th);
      return smp;
    });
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

  // Pieces end at the kinks of f''' at δ and T_set; the knee locks at T_set.
  const double t_max = opt_.max_step_time;
  const std::array<double, 3> breaks{std::min(ref_.delta, t_max), std::min(ref_.Tset, t_max), t_max};
  auto knee_lock = [&](double t, State& y) {
    if (t != ref_.Tset) return;
    // Eq. (18). The reference arrives with zero relative velocity, so this is the identity up
    // to rounding; the loss is recorded to show it.
    const JointState js = joint_state(ref_, y, t);
    const Vec3 after = knee_impact(model_, js.th, js.dth);
    r.knee_lock_loss = kinetic_energy(model_, js.th, js.dth) - kinetic_energy(model_, js.th, after);
    y[2] = after[0];
    y[3] = after[1];
  };
  const State y0{start.th[0], start.th[1], start.dth[0], start.dth[1], 0.0};
  const SegmentEnd<State> end =
      integrate_piecewise(flow, y0, breaks, witness, dirs, on_event, observer, knee_lock, opt_.tol);
  const double t = end.t;
  const State& y = end.y;
  if (end.event < 0) r.outcome = Outcome::NoHeelStrike;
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
  return walk_steps(w, start, n, sampler);
}

JointState from_section(const Vec3& s) {
  return {{s[0], -s[0], -s[0]}, {s[1], s[2], s[2]}};
}

Vec3 to_section(const JointState& j) { return {j.th[0], j.dth[0], j.dth[1]}; }

}  // namespace kneewalk::sim
