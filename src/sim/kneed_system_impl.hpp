#pragma once
// The kneed system's step, defined once for every column count K: the value step (K = 0) and the
// variational steps (K = 3: the section state; K = 6: with the reference parameters). Each K is
// instantiated in a translation unit of its own (kneed_system_*.cpp), so the three compile in
// parallel; nothing else includes this header.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/hybrid_step.hpp"
#include "sim/kneed_step.hpp"

namespace kneewalk::sim {

namespace kneed_detail {

// Reduced state (θ1, θ2, θ̇1, θ̇2, W): θ3 follows the reference; W accumulates |u_K ḟ|. With
// K > 0 columns the state carries its sensitivity Φ (kRows × K) after it, column after column.
// Its rows by name (Φ's rows too):
enum Row : int { kTheta1, kTheta2, kDtheta1, kDtheta2, kWork, kRows };
// Φ's columns by name: the section state (θ1, θ̇1, θ̇2), then (A_m, T_set, δ) when K = 6.
enum Column : int { kOnTheta1, kOnDtheta1, kOnDtheta2, kOnAm, kOnTset, kOnDelta };
template <int K>
using StateK = std::array<double, kRows*(1 + K)>;
using State = StateK<0>;

// The state by name: θ1, θ2 and their rates as stored, θ3 and θ̇3 as the knee reference makes
// them, W, and Φ's entry at (row, column). A view over the integrator's array (const or not),
// so that the step reads as the model's equations and nothing is copied.
template <class Array>
class KneedState {
 public:
  explicit KneedState(Array& y) : y_(y) {}
  auto& theta1() const { return y_[kTheta1]; }
  auto& theta2() const { return y_[kTheta2]; }
  auto& dtheta1() const { return y_[kDtheta1]; }
  auto& dtheta2() const { return y_[kDtheta2]; }
  auto& work() const { return y_[kWork]; }
  double theta3(const KneeReference& f) const { return y_[kTheta2] + f.f; }
  double dtheta3(const KneeReference& f) const { return y_[kDtheta2] + f.df; }
  auto& phi(int row, int col) const { return y_[kRows * (1 + col) + row]; }

 private:
  Array& y_;
};

// The reference, its parameter derivatives seeded in columns [3, 6) when there are 6 columns.
template <int K>
KneeReferenceT<Ad<K>> reference_ad(const ReferenceParams& ref, double t) {
  const bool seeded = K > kSectionColumns;  // an index out of range makes a constant
  return knee_reference_t(ref, ad_variable<K>(ref.Am, seeded ? kSectionColumns : K),
                          ad_variable<K>(ref.Tset, seeded ? kSectionColumns + 1 : K),
                          ad_variable<K>(ref.delta, seeded ? kSectionColumns + 2 : K), Ad<K>(t));
}

template <int K>
struct Flow {
  const KneedBiped& model;
  const ReferenceParams& ref;
  bool measure_work;
  // The right-hand side (K = 0) from the reference at t and the trig of (θ1, θ2, θ2 + f).
  void with_trig(const State& y, State& dy, const KneeReference& f, const AngleTrig& tr) const {
    const KneedState s(y);
    const ConstrainedMotion m = constrained_motion_t(model, tr, s.dtheta1(), s.dtheta2(), f);
    dy = {s.dtheta1(), s.dtheta2(), m.ddth1, m.ddth2, measure_work ? std::abs(m.u * f.df) : 0.0};
  }
  void with_reference(const State& y, State& dy, const KneeReference& f) const {
    const KneedState s(y);
    const double th[3] = {s.theta1(), s.theta2(), s.theta3(f)};
    with_trig(y, dy, f, AngleTrig(th));
  }
  void operator()(const StateK<K>& y, StateK<K>& dy, double t) const {
    if constexpr (K == 0) {
      with_reference(y, dy, knee_reference(ref, t));
    } else {
      // Variational equations: the same right-hand side in dual numbers seeded with Φ's rows.
      using A = Ad<K>;
      const KneedState s(y);
      const KneedState ds(dy);
      A x[4];
      for (int r = 0; r < 4; ++r) {
        typename A::DerType d;
        for (int k = 0; k < K; ++k) d[k] = s.phi(r, k);
        x[r] = A(y[r], d);
      }
      const KneeReferenceT<A> f = reference_ad<K>(ref, t);
      const ConstrainedMotionT<A> m = constrained_motion_t(model, x[0], x[1], x[2], x[3], f);
      const A power = m.u * f.df;
      // d|P| = sign(P) dP; the kinks of |P| are isolated in time, so W stays differentiable.
      const double v = power.value();
      const double sign = !measure_work ? 0.0 : v > 0.0 ? 1.0 : v < 0.0 ? -1.0 : 0.0;
      ds.theta1() = s.dtheta1();
      ds.theta2() = s.dtheta2();
      ds.dtheta1() = m.ddth1.value();
      ds.dtheta2() = m.ddth2.value();
      ds.work() = sign * v;
      for (int k = 0; k < K; ++k) {
        ds.phi(kTheta1, k) = s.phi(kDtheta1, k);
        ds.phi(kTheta2, k) = s.phi(kDtheta2, k);
        ds.phi(kDtheta1, k) = m.ddth1.derivatives()[k];
        ds.phi(kDtheta2, k) = m.ddth2.derivatives()[k];
        ds.phi(kWork, k) = sign * power.derivatives()[k];
      }
    }
  }
};

template <class StateT>
JointState joint_state(const ReferenceParams& ref, const StateT& y, double t) {
  const KneedState s(y);
  const KneeReference f = knee_reference(ref, t);
  return {full_angles(s.theta1(), s.theta2(), f.f), {s.dtheta1(), s.dtheta2(), s.dtheta3(f)}};
}

// The step's sensitivity at an event: its quantities as functions of (θ1, θ2, θ̇1, θ̇2, t, A_m,
// T_set, δ) with their gradients (Grad), Φ and F there, and the derivative along the columns of
// a quantity q taken where a witness w vanishes (sim/variational.hpp).
template <int K>
struct EventSensitivity {
  using Row = Eigen::Matrix<double, 1, K>;
  Grad x[4];
  KneeReferenceT<Grad> f;
  Grad th[3], dth[3];
  Eigen::Matrix<double, kRows, K> phi;   // Φ at the event
  Eigen::Matrix<double, kRows, 1> rate;  // F at the event
  Eigen::Matrix<double, kParamColumns, K> dp = Eigen::Matrix<double, kParamColumns, K>::Zero();

  EventSensitivity(const Flow<K>& flow, const StateK<K>& y, double t) {
    for (int r = 0; r < 4; ++r) x[r] = ad_variable<kGradVars>(y[r], r);
    f = knee_reference_t(flow.ref, ad_variable<kGradVars>(flow.ref.Am, 5), ad_variable<kGradVars>(flow.ref.Tset, 6),
                         ad_variable<kGradVars>(flow.ref.delta, 7), ad_variable<kGradVars>(t, 4));
    th[0] = x[0];
    th[1] = x[1];
    th[2] = x[1] + f.f;
    dth[0] = x[2];
    dth[1] = x[3];
    dth[2] = x[3] + f.df;
    for (int r = 0; r < kRows; ++r)
      for (int k = 0; k < K; ++k) phi(r, k) = KneedState(y).phi(r, k);
    State y0, dy0;
    std::copy_n(y.begin(), kRows, y0.begin());
    Flow<0>{flow.model, flow.ref, flow.measure_work}(y0, dy0, t);
    for (int r = 0; r < kRows; ++r) rate[r] = dy0[r];
    if constexpr (K > kSectionColumns) dp.template rightCols<kParamColumns>().setIdentity();
  }
  Row directional(const Grad& q) const {
    return q.derivatives().template head<4>().transpose() * phi.template topRows<4>() +
           q.derivatives().template tail<kParamColumns>().transpose() * dp;
  }
  double rate_of(const Grad& q) const {
    return q.derivatives().template head<4>().dot(rate.template head<4>()) + q.derivatives()[4];
  }
  Row event_time(const Grad& w) const { return -directional(w) / rate_of(w); }  // ∂τ
  Row at_event(const Grad& q, const Grad& w) const { return directional(q) + rate_of(q) * event_time(w); }
};

}  // namespace kneed_detail

using namespace kneed_detail;

template <int K>
void KneedSystem<K>::flow(const State& y, State& dy, double t) const {
  Flow<K>{model_, ref_, opt_.measure_work}(y, dy, t);
}

template <int K>
void KneedSystem<K>::time_parts(const double* t, TimePart* out, std::size_t n) const requires(K == 0) {
  std::size_t i = 0;
  for (; i + 1 < n; i += 2) {
    const auto both = knee_reference_pair(ref_, t[i], t[i + 1]);
    out[i] = both[0];
    out[i + 1] = both[1];
  }
  if (i < n) out[i] = knee_reference(ref_, t[i]);
}

template <int K>
void KneedSystem<K>::flow(const State& y, State& dy, double, const TimePart& f, const Anchor& from) const
    requires(K == 0) {
  const KneedState s(y);
  const double th[3] = {s.theta1(), s.theta2(), s.theta3(f)};
  AngleTrig tr;
  if (!trig_near(from.th, from.tr, th, tr)) tr = AngleTrig(th);
  Flow<0>{model_, ref_, opt_.measure_work}.with_trig(y, dy, f, tr);
}

template <int K>
void KneedSystem<K>::anchor_flow(const State& y, State& dy, double, const TimePart& f, Anchor& at) const
    requires(K == 0) {
  const KneedState s(y);
  at = {{s.theta1(), s.theta2(), s.theta3(f)}, {}};
  at.tr = AngleTrig(at.th);
  Flow<0>{model_, ref_, opt_.measure_work}.with_trig(y, dy, f, at.tr);
}

template <int K>
JointState KneedSystem<K>::joint_state(double t, const State& y) const {
  return sim::joint_state(ref_, y, t);
}

template <int K>
double KneedSystem<K>::touchdown(const Vec3& th) const {
  const double a[3] = {th[0], th[1], th[2]};
  return touchdown(AngleTrig(a));
}

template <int K>
double KneedSystem<K>::touchdown(const AngleTrig& tr) const {
  const double c = clearance(model_, tr);
  if (ground_.ahead == ground_.behind) return c - ground_.ahead;
  return c - (swing_foot_lead(model_, tr) > 0.0 ? ground_.ahead : ground_.behind);
}

template <int K>
std::array<double, KneedSystem<K>::witness_specs.size()> KneedSystem<K>::witnesses(double t, const State& y) const {
  const KneedState s(y);
  // One sine and cosine per angle for all six (each witness alone is the same expression).
  const KneeReference f = knee_reference(ref_, t);
  const double th[3] = {s.theta1(), s.theta2(), s.theta3(f)}, dth[3] = {s.dtheta1(), s.dtheta2(), s.dtheta3(f)};
  const AngleTrig tr(th);
  return {touchdown(tr),
          swing_foot_lead(model_, tr),
          s.dtheta1(),
          std::numbers::pi / 2 - std::abs(s.theta1()),
          clearance_rate(model_, tr, dth),
          constrained_motion_t(model_, tr, s.dtheta1(), s.dtheta2(), f).ddth1};
}

template <int K>
double KneedSystem<K>::witness(std::size_t which, double t, const State& y) const {
  const KneedState s(y);
  switch (which) {
    case kTurnBack: return s.dtheta1();
    case kFall: return std::numbers::pi / 2 - std::abs(s.theta1());
    default: break;
  }
  const KneeReference f = knee_reference(ref_, t);
  const Vec3 th = full_angles(s.theta1(), s.theta2(), f.f);
  switch (which) {
    case kTouchdown: return touchdown(th);
    case kPassing: return swing_foot_lead(model_, th);
    case kDip: return clearance_rate(model_, th, Vec3{s.dtheta1(), s.dtheta2(), s.dtheta3(f)});
    default: return constrained_motion(model_, s.theta1(), s.theta2(), s.dtheta1(), s.dtheta2(), f).ddth1;
  }
}

template <int K>
bool KneedSystem<K>::on_event(int which, double t, const State& y, Record& rec) const {
  StepResult& r = rec.step;
  const JointState js = joint_state(t, y);
  // Met where the levels change, below the upper one: the foot hits the riser of a step up.
  auto below_upper_level = [&] { return clearance(model_, js.th) < ground_.ahead - 1e-9; };
  auto end_scuffed = [&] {
    r.scuffed = true;
    r.outcome = Outcome::Scuffed;
    return true;
  };
  switch (which) {
    case kTouchdown: {
      const bool ahead = swing_foot_lead(model_, js.th) > 0.0;
      if (ahead && below_upper_level()) return end_scuffed();
      r.scuffed = r.scuffed || !ahead;
      const std::optional<Outcome> end = touchdown_outcome(ahead, t, ref_.Tset, opt_);
      if (end) r.outcome = *end;
      return end.has_value();
    }
    case kPassing:
      if (!r.midswing_clearance) {
        r.midswing_clearance = clearance(model_, js.th);
        if constexpr (K > 0) {
          const EventSensitivity<K> e(Flow<K>{model_, ref_, opt_.measure_work}, y, t);
          rec.d_midswing = e.at_event(clearance_t(model_, e.th), swing_foot_lead_t(model_, e.th));
        }
      }
      // The foot reaches the edge of a step up. The touchdown witness jumps below zero at this
      // same instant; judged here too, the outcome does not hang on which of the two simultaneous
      // events is handled first.
      if (ground_.ahead > ground_.behind && below_upper_level()) return end_scuffed();
      return false;
    case kDip: {
      const double c = clearance(model_, js.th);
      if (c < r.min_clearance) {
        if constexpr (K > 0) {
          // At a dip the clearance is stationary in time: dτ drops out (envelope).
          const EventSensitivity<K> e(Flow<K>{model_, ref_, opt_.measure_work}, y, t);
          rec.d_min = e.at_event(clearance_t(model_, e.th), clearance_rate_t(model_, e.th, e.dth));
        }
      }
      r.min_clearance = std::min(r.min_clearance, c);
      // A dip below the ground is a scuff whose two crossings fell within one step.
      if (c < ground_.behind && swing_foot_lead(model_, js.th) <= 0.0) {
        if (opt_.scuffing == Scuffing::EndsStep) return end_scuffed();
        r.scuffed = true;
      }
      return false;
    }
    case kSlowest: return false;
    case kTurnBack: r.outcome = Outcome::SteppedBack; return true;
    default: r.outcome = Outcome::Fell; return true;
  }
}

template <int K>
boost::container::small_vector<double, 3> KneedSystem<K>::breaks() const {
  const double t_max = opt_.max_step_time;
  boost::container::small_vector<double, 3> out{std::min(ref_.delta, t_max)};
  if (ref_.table)
    for (std::size_t i = 1; i + 1 < ref_.table->knots().size(); ++i)
      out.push_back(std::min(ref_.table->knots()[i] * ref_.Tset, t_max));
  out.insert(out.end(), {std::min(ref_.Tset, t_max), t_max});
  return out;
}

template <int K>
Vec3 KneedSystem<K>::knee_lock(const JointState& before) const {
  return knee_impact(model_, before.th, before.dth);
}

template <int K>
void KneedSystem<K>::at_break(double t, State& y, Record& rec) const {
  const KneedState s(y);
  if (t != ref_.Tset) return;
  // The reference arrives with zero relative velocity, so the lock is the identity up to
  // rounding; the loss is recorded to show it. Φ passes through it (variational.hpp).
  const JointState js = joint_state(t, y);
  const Vec3 after = knee_lock(js);
  rec.step.knee_lock_loss = kinetic_energy(model_, js.th, js.dth) - kinetic_energy(model_, js.th, after);
  if constexpr (K > kSectionColumns) {
    // Eq. (4)'s f̈ vanishes at T_set, so the flow is continuous across the lock. A Bézier or a
    // sampled flexion arrives with f̈ ≠ 0: the lock at τ = T_set then moves Φ's T_set column by
    // the saltation (F⁻ − F⁺) ∂τ/∂T_set, F⁺ the flow of the locked knee (f = ḟ = f̈ = 0).
    if (!ref_.shape.empty() || ref_.table) {
      const kneed_detail::Flow<0> plain{model_, ref_, opt_.measure_work};
      kneed_detail::State before, locked, rate_before, rate_after;
      std::copy_n(y.begin(), kRows, before.begin());
      plain(before, rate_before, t);
      locked = before;
      locked[kDtheta1] = after[0];
      locked[kDtheta2] = after[1];
      plain.with_reference(locked, rate_after, KneeReference{});
      for (int r = 0; r < kRows; ++r) s.phi(r, kneed_detail::kOnTset) += rate_before[r] - rate_after[r];
    }
  }
  s.dtheta1() = after[0];
  s.dtheta2() = after[1];
}

template <int K>
HeelStrike KneedSystem<K>::heel_strike(const JointState& before, double x_foot) const {
  return kneewalk::heel_strike(model_, before.th, before.dth, x_foot);
}

template <int K>
typename KneedSystem<K>::Record KneedSystem<K>::open(const JointState& start) const {
  Record rec;
  rec.step.start = start;
  rec.step.before_impact = start;
  rec.step.min_clearance = std::numeric_limits<double>::infinity();
  return rec;
}

template <int K>
bool KneedSystem<K>::refuse(const JointState& start, Record& rec) const {
  StepResult& r = rec.step;
  if (!(start.dth[0] > 0.0)) {
    r.outcome = Outcome::SteppedBack;
    return true;
  }
  // A trailing foot that cannot rise scuffs at once (its witness starts at zero).
  if (clearance_rate(model_, start.th, start.dth) < 0.0 && clearance(model_, start.th) - ground_.behind <= 1e-12) {
    r.scuffed = true;
    if (opt_.scuffing == Scuffing::EndsStep) {
      r.outcome = Outcome::Scuffed;
      return true;
    }
  }
  return false;
}

template <int K>
typename KneedSystem<K>::State KneedSystem<K>::initial_state(const JointState& start) const {
  State y0{};
  const KneedState s0(y0);
  s0.theta1() = start.th[0];
  s0.theta2() = start.th[1];
  s0.dtheta1() = start.dth[0];
  s0.dtheta2() = start.dth[1];
  if constexpr (K > 0) {
    // Φ(0) = ∂x0/∂s on the section, where θ2 = −θ1.
    s0.phi(kTheta1, kOnTheta1) = 1.0;
    s0.phi(kTheta2, kOnTheta1) = -1.0;
    s0.phi(kDtheta1, kOnDtheta1) = 1.0;
    s0.phi(kDtheta2, kOnDtheta2) = 1.0;
  }
  return y0;
}

template <int K>
Sample KneedSystem<K>::sample(double t, const State& s, double x_foot) const {
  const KneeReference f = knee_reference(ref_, t);
  Sample smp;
  smp.phase = t < ref_.Tset ? 1 : 2;
  smp.state = joint_state(t, s);
  smp.x_foot = x_foot;
  smp.torque = constrained_motion(model_, s[kTheta1], s[kTheta2], s[kDtheta1], s[kDtheta2], f).u;
  smp.energy = total_energy(model_, smp.state.th, smp.state.dth);
  smp.clearance = clearance(model_, smp.state.th);
  return smp;
}

template <int K>
void KneedSystem<K>::close(const JointState& start, double x_foot, const SegmentEnd<State>& end, Record& rec) const {
  StepResult& r = rec.step;
  r.knee_work = KneedState(end.y).work();
  r.before_impact = joint_state(end.t, end.y);
  if (!std::isfinite(r.min_clearance)) r.min_clearance = r.midswing_clearance.value_or(0.0);
  const Kinematics k0 = kinematics(model_, start.th, x_foot);
  const Kinematics k1 = kinematics(model_, r.before_impact.th, x_foot);
  r.hip_advance = k1.hip.x - k0.hip.x;
}

template <int K>
void KneedSystem<K>::land(double x_foot, const SegmentEnd<State>& end, Record& rec) const {
  StepResult& r = rec.step;
  const HeelStrike hs = heel_strike(r.before_impact, x_foot);
  r.next = {hs.th, hs.dth};
  r.x_foot_next = hs.x_foot;
  r.impact_loss = extended_kinetic_energy(model_, hs.before.q, hs.before.dq) -
                  extended_kinetic_energy(model_, hs.after.q, hs.after.dq);

  if constexpr (K > 0) {
    const double t = end.t;
    const State& y = end.y;
    const KneedState s(y);
    StepSensitivity* sens = sens_;
    const EventSensitivity<K> e(Flow<K>{model_, ref_, opt_.measure_work}, y, t);
    const Grad w = clearance_t(model_, e.th);
    const Eigen::Matrix<double, 1, K> dtau = e.event_time(w);
    const Eigen::Matrix<double, 4, K> before = e.phi.template topRows<4>() + e.rate.template head<4>() * dtau;
    const std::array<Grad, 4> post = reduced_heel_strike(model_, e.x, e.f);
    Eigen::Matrix4d Dx;
    Eigen::Vector4d Dt;
    Eigen::Matrix<double, 4, kParamColumns> Dp;
    for (int i = 0; i < 4; ++i) {
      Dx.row(i) = post[i].derivatives().template head<4>().transpose();
      Dt[i] = post[i].derivatives()[4];
      Dp.row(i) = post[i].derivatives().template tail<kParamColumns>().transpose();
    }
    const Eigen::Matrix<double, 4, K> after = Dx * before + Dt * dtau + Dp * e.dp;
    sens->columns = K;
    sens->next.resize(3, K);
    sens->next << after.row(0), after.row(2), after.row(3);
    sens->duration = dtau;
    sens->knee_work = e.phi.row(4) + e.rate[4] * dtau;
    const BipedParams& p = model_.params();
    const double L = p.l - p.R;
    Eigen::Matrix<double, 1, K> d_start = Eigen::Matrix<double, 1, K>::Zero();
    d_start[0] = p.R + L * std::cos(r.start.th[0]);  // the hip's x at the start moves with θ1(0)
    sens->hip_advance = (p.R + L * std::cos(s.theta1())) * before.row(0) - d_start;
    sens->midswing_clearance = rec.d_midswing;
    sens->min_clearance = rec.d_min;
    // Saltation matrix; the flow after the strike is the next step's at its time 0.
    StateK<0> x_post{}, f_post;
    for (int i = 0; i < 4; ++i) x_post[i] = post[i].value();
    Flow<0>{model_, ref_, false}(x_post, f_post, 0.0);
    const Eigen::Vector4d Fm = e.rate.template head<4>();
    const Eigen::Vector4d Fp(f_post[0], f_post[1], f_post[2], f_post[3]);
    const Eigen::RowVector4d wx = w.derivatives().template head<4>().transpose();
    sens->impact_jacobian = Dx;
    sens->saltation = Dx + (Fp - Dx * Fm - Dt) * wx / e.rate_of(w);
  }
}

template <int K>
StepResult kneed_step(const KneedSystem<K>& system, const JointState& start, double x_foot, double t0,
                      Sampler* sampler) {
  return walking_step(system, start, x_foot, t0, sampler);
}

}  // namespace kneewalk::sim
