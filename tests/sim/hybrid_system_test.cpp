// The kneed walker and the double pendulum as hybrid systems (sim/hybrid.hpp): their witnesses
// and reset maps called directly, checked against invariants the derivation does not use.
#include <gtest/gtest.h>

#include <cmath>
#include <string_view>
#include <vector>

#include "analysis/gait.hpp"
#include "sim/double_pendulum.hpp"
#include "sim/walker.hpp"

using namespace kneewalk;
using namespace kneewalk::sim;

namespace {

const Vec3 kFixed = analysis::paper_fixed_point();
using System = KneedSystem<>;

// Independent point-mass kinematics (not the model's): e(θ) = (sin θ, cos θ) points from a
// segment's lower end toward the hip; ė = θ̇ (cos θ, −sin θ).
struct P {
  double x, z;
};
P operator+(P a, P b) { return {a.x + b.x, a.z + b.z}; }
P operator-(P a, P b) { return {a.x - b.x, a.z - b.z}; }
P operator*(double k, P a) { return {k * a.x, k * a.z}; }
P e(double th) { return {std::sin(th), std::cos(th)}; }
P de(double th, double w) { return {w * std::cos(th), -w * std::sin(th)}; }
double cross(P a, P b) { return a.x * b.z - a.z * b.x; }

// The robot in single support: the stance foot (radius R) rolls from x_foot, the stance leg is
// one rigid body (m1, r1 from the sole end, inertia I), the swing leg two point masses.
struct Body {
  P hip, vhip, contact;
  std::vector<double> m;
  std::vector<P> pos, vel;  // swing-leg masses first (m2, m3), then the stance leg's centre
  double stance_spin;       // I θ̇1, in cross()'s sense
};
Body body(const BipedParams& p, const JointState& s, double x_foot) {
  const double L = p.l - p.R;
  Body b;
  const P centre{x_foot + p.R * s.th[0], p.R}, vcentre{p.R * s.dth[0], 0.0};
  b.contact = {centre.x, 0.0};
  b.hip = centre + L * e(s.th[0]);
  b.vhip = vcentre + L * de(s.th[0], s.dth[0]);
  b.m = {p.m2, p.m3, p.m1()};
  b.pos = {b.hip - p.r2 * e(s.th[1]), b.hip - p.a2 * e(s.th[1]) - p.r3 * e(s.th[2]),
           centre + (p.r1() - p.R) * e(s.th[0])};
  b.vel = {b.vhip - p.r2 * de(s.th[1], s.dth[1]), b.vhip - p.a2 * de(s.th[1], s.dth[1]) - p.r3 * de(s.th[2], s.dth[2]),
           vcentre + (p.r1() - p.R) * de(s.th[0], s.dth[0])};
  b.stance_spin = -p.I() * s.dth[0];  // cross(e, ė) = −θ̇
  return b;
}
// Angular momentum of the whole robot about a ground point, and of the swing leg about the hip.
double momentum_about(const BipedParams& p, const JointState& s, double x_foot, P about) {
  const Body b = body(p, s, x_foot);
  double h = b.stance_spin + p.mH * cross(b.hip - about, b.vhip);
  for (std::size_t i = 0; i < b.m.size(); ++i) h += b.m[i] * cross(b.pos[i] - about, b.vel[i]);
  return h;
}
// A leg of two point masses (thigh m2, shank m3) hanging from a hip moving at vhip.
double leg_momentum_about_hip(const BipedParams& p, P vhip, double thigh, double dthigh, double shank, double dshank) {
  const P r2 = -p.r2 * e(thigh), r3 = P{0, 0} - p.a2 * e(thigh) - p.r3 * e(shank);
  const P v2 = vhip - p.r2 * de(thigh, dthigh), v3 = vhip - p.a2 * de(thigh, dthigh) - p.r3 * de(shank, dshank);
  return p.m2 * cross(r2, v2) + p.m3 * cross(r3, v3);
}
double swing_leg_momentum_about_hip(const BipedParams& p, const JointState& s) {
  return leg_momentum_about_hip(p, body(p, s, 0.0).vhip, s.th[1], s.dth[1], s.th[2], s.dth[2]);
}

std::vector<Sample> record(const Walker& w, const JointState& start, StepResult& r) {
  std::vector<Sample> out;
  Sampler s;
  s.dt = 1e-3;
  s.emit = [&](const Sample& x) { out.push_back(x); };
  r = w.step(start, 0.0, 0.0, &s);
  return out;
}

// Witness `which` is zero at the step's reported end, and has its declared sign (positive for
// a downward crossing) at every sample of the last `window` seconds before it.
void expect_fires_at_end(const Walker& w, const JointState& start, System::Witness which, double window) {
  const System sys = w.system();
  StepResult r;
  const auto samples = record(w, start, r);
  const double sign = System::witness_specs[which].direction == Crossing::Down ? 1.0 : -1.0;
  EXPECT_NEAR(sys.witnesses(r.duration, sys.initial_state(r.before_impact))[which], 0.0, 1e-10)
      << System::witness_specs[which].name;
  int seen = 0;
  for (const Sample& smp : samples) {
    if (smp.t >= r.duration || smp.t < r.duration - window) continue;
    EXPECT_GT(sign * sys.witnesses(smp.t, sys.initial_state(smp.state))[which], 0.0)
        << System::witness_specs[which].name << " at t = " << smp.t;
    ++seen;
  }
  EXPECT_GT(seen, 10);
}

}  // namespace

TEST(KneedSystem, WitnessesAreNamedOnceEach) {
  std::vector<std::string_view> names;
  for (const WitnessSpec& s : System::witness_specs) {
    EXPECT_FALSE(s.name.empty());
    for (auto n : names) EXPECT_NE(n, s.name);
    names.push_back(s.name);
  }
  EXPECT_EQ(System::witness_specs[System::kTouchdown].name, "touchdown");
}

TEST(KneedSystem, EachWitnessAloneEqualsTheSetsToTheBit) {
  // The root searches read witness(i, t, y); the step's outcome must not depend on which form.
  const Walker w(BipedParams{}, ReferenceParams{});
  const System sys = w.system();
  StepResult r;
  const auto samples = record(w, from_section(kFixed), r);
  ASSERT_GT(samples.size(), 100u);
  for (std::size_t k = 0; k < samples.size(); k += 17) {
    const System::State y = sys.initial_state(samples[k].state);
    const auto all = sys.witnesses(samples[k].t, y);
    for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(sys.witness(i, samples[k].t, y), all[i]) << i;
  }
}

TEST(KneedSystem, TouchdownWitnessVanishesAtTheReportedHeelStrike) {
  const Walker w(BipedParams{}, ReferenceParams{});
  StepResult r;
  record(w, from_section(kFixed), r);
  ASSERT_EQ(r.outcome, Outcome::Walked);
  expect_fires_at_end(w, from_section(kFixed), System::kTouchdown, 0.3);
}

TEST(KneedSystem, TurnBackWitnessVanishesWhereTheStepReportsSteppedBack) {
  const Walker w(BipedParams{}, ReferenceParams{});
  const JointState start = from_section({-0.2548, 0.3, 0.9});
  ASSERT_EQ(w.step(start).outcome, Outcome::SteppedBack);
  expect_fires_at_end(w, start, System::kTurnBack, 0.05);
}

TEST(KneedSystem, FallWitnessVanishesWhereTheStepReportsFell) {
  SimOptions opt;
  opt.scuffing = Scuffing::Ignored;
  ReferenceParams ref;
  ref.Am = 0.0;  // a straight swing leg, too slow to catch a stance leg thrown forward
  const Walker w(BipedParams{}, ref, opt);
  const JointState start = from_section({-0.2548, 4.0, 0.0});
  ASSERT_EQ(w.step(start).outcome, Outcome::Fell) << to_string(w.step(start).outcome);
  expect_fires_at_end(w, start, System::kFall, 0.05);
}

TEST(KneedSystem, HeelStrikeResetConservesMomentumAboutTheNewContactAndLosesEnergy) {
  const BipedParams p;
  const Walker w(p, ReferenceParams{});
  const System sys = w.system();
  for (const Vec3& s : {kFixed, Vec3{-0.27, 1.15, 0.8}, Vec3{-0.23, 1.0, 1.0}}) {
    const StepResult r = w.step(from_section(s), 0.25);
    ASSERT_EQ(r.outcome, Outcome::Walked);
    const HeelStrike hs = sys.heel_strike(r.before_impact, 0.25);
    // The step applied this very reset.
    EXPECT_EQ(hs.th, r.next.th);
    EXPECT_EQ(hs.dth, r.next.dth);
    // After the strike the struck foot is the stance foot: its contact is where x_foot_next puts it.
    const P contact{hs.x_foot + p.R * hs.th[0], 0.0};
    const double h0 = momentum_about(p, r.before_impact, 0.25, contact);
    const double h1 = momentum_about(p, {hs.th, hs.dth}, hs.x_foot, contact);
    EXPECT_NEAR(h1, h0, 1e-12 * std::abs(h0));
    EXPECT_GT(r.impact_loss, 0.0);
    EXPECT_LT(kinetic_energy(w.model(), hs.th, hs.dth),
              kinetic_energy(w.model(), r.before_impact.th, r.before_impact.dth));
    // The old stance leg lifts off without an impulse at its foot: only the hip pushes on it, so
    // its angular momentum about the hip is kept; after the exchange it is the swing leg.
    const JointState& b = r.before_impact;
    const double before = leg_momentum_about_hip(p, body(p, b, 0.25).vhip, b.th[0], b.dth[0], b.th[0], b.dth[0]);
    EXPECT_NEAR(swing_leg_momentum_about_hip(p, {hs.th, hs.dth}), before, 1e-12 * std::max(1.0, std::abs(before)));
  }
}

TEST(KneedSystem, KneeLockResetConservesMomentaAndNeverGainsEnergy) {
  // At the walker's lock the knee arrives at rest; off the gait it need not: lock a knee that
  // still flexes and check what an internal impulse must keep.
  const BipedParams p;
  const Walker w(p, ReferenceParams{});
  const System sys = w.system();
  for (const double rel : {-2.0, -0.5, 0.7, 3.0}) {
    const JointState before{{-0.2, 0.3, 0.9}, {1.1, 0.4, 0.4 + rel}};
    const Vec3 after = sys.knee_lock(before);
    EXPECT_NEAR(after[1], after[2], 1e-12);  // locked
    const JointState locked{before.th, after};
    const P contact{0.1 + p.R * before.th[0], 0.0};
    const double h0 = momentum_about(p, before, 0.1, contact);
    EXPECT_NEAR(momentum_about(p, locked, 0.1, contact), h0, 1e-12 * std::max(1.0, std::abs(h0)));
    EXPECT_NEAR(swing_leg_momentum_about_hip(p, locked) - swing_leg_momentum_about_hip(p, before), 0.0, 1e-12);
    EXPECT_LT(kinetic_energy(w.model(), before.th, after), kinetic_energy(w.model(), before.th, before.dth));
  }
}

TEST(KneedSystem, KneeLockAtTheBreakIsTheStepsOwn) {
  // The reset at T_set leaves a knee arriving with the reference's zero relative velocity as it was.
  const Walker w(BipedParams{}, ReferenceParams{});
  const System sys = w.system();
  const auto b = sys.breaks();
  EXPECT_EQ(b[1], ReferenceParams{}.Tset);
  System::State y = sys.initial_state(from_section(kFixed));
  y[1] = y[1] + 0.1;  // any state: the reference fixes the knee's velocity
  System::Record rec;
  const System::State y0 = y;
  sys.at_break(b[1], y, rec);
  EXPECT_NEAR(y[2], y0[2], 1e-12);
  EXPECT_NEAR(y[3], y0[3], 1e-12);
  EXPECT_LT(std::abs(rec.step.knee_lock_loss), 1e-12);
  // Other breaks reset nothing.
  System::State z = y0;
  sys.at_break(b[0], z, rec);
  EXPECT_EQ(z, y0);
}

TEST(PendulumSystem, KneeLockNeverGainsEnergyAndLocksTheKnee) {
  const KneedBiped model(BipedParams{});
  const ReferenceParams ref;
  const Tolerances tol;
  const PendulumSystem sys(model, ref, 2.0, tol);
  const double t = 0.35;  // mid-flexion (ḟ ≠ 0), where a lock would be a real collision
  const KneeReference f = knee_reference(ref, t);
  for (const double v : {-1.0, 0.5, 2.0}) {
    const PendulumSystem::State y{0.2, v};
    const Vec3 th = full_angles(0.0, y[0], f.f), dth{0.0, y[1], y[1] + f.df};
    ASSERT_GT(std::abs(f.df), 0.1);
    const Vec3 after = sys.knee_lock(t, y);
    EXPECT_NEAR(after[1], after[2], 1e-12);
    EXPECT_LT(kinetic_energy(model, th, after), kinetic_energy(model, th, dth));
  }
  // The run's own lock, at T_set, loses nothing: the reference arrives at rest.
  const PendulumRun run = simulate_double_pendulum(model, ref, 0.3, 2.0, 0.01);
  EXPECT_LT(std::abs(run.knee_lock_loss), 1e-9);
  EXPECT_NEAR(run.energy_end, run.energy_at_lock, 1e-7);  // passive after the lock
}
