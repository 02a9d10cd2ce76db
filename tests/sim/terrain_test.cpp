// Ground height and slope: the heel strike onto a step up or down keeps the impact's
// invariants, the potential energy moves by M g h across the exchange of legs, a passive walk
// down a staircase loses exactly its impact losses in absolute energy, and the slope's gravity
// is the gradient of its potential.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/gait.hpp"
#include "sim/walker.hpp"

using namespace kneewalk;
using namespace kneewalk::sim;

namespace {
const Vec3 kFixed = analysis::paper_fixed_point();

double total_mass(const KneedBiped& m) { return m.mass_sums().m; }
}  // namespace

TEST(Terrain, HeelStrikeOntoAStepUpOrDownKeepsTheImpactInvariants) {
  const Walker w(BipedParams{}, ReferenceParams{});
  // Steps up below the swing foot's 11.1 mm clearance where it passes the stance foot (the edge).
  for (const double h : {-0.02, -0.005, 0.005, 0.01}) {
    const StepResult r = w.step(from_section(kFixed), 0.0, 0.0, nullptr, Ground{0.0, h});
    ASSERT_EQ(r.outcome, Outcome::Walked) << h;
    const Vec3& th = r.before_impact.th;
    EXPECT_NEAR(clearance(w.model(), th), h, 1e-12) << h;  // the arc touches z = h
    EXPECT_GT(swing_foot_lead(w.model(), th), 0.0);
    // With straight legs, (l − R)(cos θ1 − cos θ2) = h: a step up is met with the swing leg
    // reaching further than the stance leg leans (|θ2| > |θ1|, θ2 < 0), a step down the reverse.
    EXPECT_LT(h * (th[0] + th[1]), 0.0) << h;
    const HeelStrike hs = heel_strike(w.model(), r.before_impact.th, r.before_impact.dth, 0.0);
    EXPECT_NEAR(hs.before.q[5] - w.params().R, h, 1e-12);  // the new foot's centre above z = h
    const Vec2 contact{hs.before.q[4], hs.before.q[5] - w.params().R};
    const double L0 = angular_momentum(w.model(), hs.before.q, hs.before.dq, contact);
    const double L1 = angular_momentum(w.model(), hs.after.q, hs.after.dq, contact);
    EXPECT_NEAR(L0, L1, 1e-12 * std::abs(L0)) << h;
    EXPECT_GT(r.impact_loss, 0.0) << h;  // no energy gain
    // After the strike the swing foot stands on the old level, −h below the new stance level.
    EXPECT_NEAR(clearance(w.model(), r.next.th), -h, 1e-12) << h;
    // Potential energy measured from the old level equals that from the new level plus M g h.
    EXPECT_NEAR(potential_energy(w.model(), th),
                potential_energy(w.model(), r.next.th) + total_mass(w.model()) * w.params().g * h, 1e-11)
        << h;
  }
}

// A step up is met at the edge, where the swing foot passes the stance foot: taller than the
// foot's clearance there, the foot hits the riser (scuffed, at the passing time); lower, it walks.
// At the edge the touchdown witness jumps below zero as the passing witness crosses: the outcome
// must not depend on which of the two is handled first.
TEST(Terrain, AStepUpTallerThanTheClearanceAtTheEdgeIsARiserHit) {
  const Walker w(BipedParams{}, ReferenceParams{});
  const StepResult level = w.step(from_section(kFixed));
  ASSERT_TRUE(level.midswing_clearance.has_value());
  const double c = *level.midswing_clearance;
  EXPECT_NEAR(c, 0.0111, 1e-4);
  for (const double h : {c + 1e-4, 0.02, 0.05}) {
    const StepResult r = w.step(from_section(kFixed), 0.0, 0.0, nullptr, Ground{0.0, h});
    EXPECT_EQ(r.outcome, Outcome::Scuffed) << h;
    EXPECT_TRUE(r.scuffed) << h;
    EXPECT_LT(r.duration, 0.5) << h;  // at the edge, mid-swing, not at a later touchdown
  }
  EXPECT_EQ(w.step(from_section(kFixed), 0.0, 0.0, nullptr, Ground{0.0, c - 1e-4}).outcome, Outcome::Walked);
}

TEST(Terrain, PassiveWalkDownAStaircaseLosesItsImpactLossesInAbsoluteEnergy) {
  ReferenceParams ref;
  ref.Am = 0.0;  // knee locked, no actuator work: the absolute energy changes only at impacts
  SimOptions opt;
  opt.scuffing = Scuffing::Ignored;
  const Walker w(BipedParams{}, ref, opt);
  const double h = -0.01;
  const double Mg = total_mass(w.model()) * w.params().g;
  JointState s = from_section(kFixed);
  double ground = 0.0, behind = 0.0, losses = 0.0;
  const double E0 = total_energy(w.model(), s.th, s.dth);
  int walked = 0;
  for (; walked < 4; ++walked) {
    const StepResult r = w.step(s, 0.0, 0.0, nullptr, Ground{behind, h});
    if (r.outcome != Outcome::Walked) break;
    losses += r.impact_loss + r.knee_lock_loss;
    ground += h;
    behind = -h;
    s = r.next;
    const double E = total_energy(w.model(), s.th, s.dth) + Mg * ground;
    EXPECT_NEAR(E, E0 - losses, 1e-8 * E0) << "step " << walked;
  }
  EXPECT_GE(walked, 2);
  EXPECT_LT(ground, -0.015);  // it really went down
}

TEST(Terrain, SlopeGravityIsTheGradientOfItsPotential) {
  BipedParams p;
  p.slope = 0.05;
  const KneedBiped m(p);
  const Vec3 th{-0.2, 0.3, 0.5}, zero = Vec3::Zero();
  const Dynamics d = dynamics(m, th, zero);
  const double a[3] = {th[0], th[1], th[2]}, z[3] = {0, 0, 0};
  const DynamicsT<double> c = dynamics_closed_t(m, a, z);
  for (int i = 0; i < 3; ++i) {
    Vec3 e = Vec3::Zero();
    e[i] = 1e-6;
    const double grad = (potential_energy(m, th + e) - potential_energy(m, th - e)) / 2e-6;
    EXPECT_NEAR(d.g[i], grad, 1e-6);
    EXPECT_NEAR(c.g[i], d.g[i], 1e-12);
  }
  // Downhill (γ > 0) gravity pulls the stance leg forward at θ1 = 0.
  const Vec3 upright = Vec3::Zero();
  EXPECT_LT(dynamics(m, upright, zero).g[0], 0.0);
  BipedParams bad;
  bad.slope = 1.0;
  EXPECT_THROW(KneedBiped{bad}, ParameterError);
}

TEST(Terrain, PassiveFlowOnASlopeConservesEnergy) {
  BipedParams p;
  p.slope = 0.03;
  ReferenceParams ref;
  ref.Am = 0.0;
  SimOptions opt;
  opt.scuffing = Scuffing::Ignored;
  const Walker w(p, ref, opt);
  std::vector<Sample> out;
  Sampler s;
  s.dt = 1e-2;
  s.emit = [&](const Sample& x) { out.push_back(x); };
  w.step(from_section(kFixed), 0.0, 0.0, &s);
  ASSERT_GT(out.size(), 20u);
  for (const auto& x : out) EXPECT_NEAR(x.energy, out.front().energy, 1e-8);
}
