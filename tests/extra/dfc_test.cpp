// Delayed feedback control of the gait: the controlled walker keeps the uncontrolled
// fixed point, its augmented Jacobian is right, and beyond the flip it walks period 1 where the
// uncontrolled walker walks period 2.
#include <gtest/gtest.h>

#include "analysis/bifurcation.hpp"
#include "analysis/dfc.hpp"

using namespace kneewalk;
using namespace kneewalk::analysis;

namespace {

// R = 0.50 m at A_m = 1.35, beyond the first flip (A_m ≈ 1.313), scuffing ignored as in Fig. 13.
sim::Walker beyond_flip(double tol = 0.0) {
  BipedParams b;
  b.R = 0.50;
  ReferenceParams r;
  r.Am = 1.35;
  sim::SimOptions o;
  o.scuffing = sim::Scuffing::Ignored;
  if (tol > 0) o.tol.abs = o.tol.rel = tol;
  return sim::Walker(b, r, o);
}

const GaitFixedPoint& unstable_gait() {
  static const GaitFixedPoint g = locate_gait(beyond_flip(), paper_fixed_point(), 200);
  return g;
}

const dfc::Control kControl{.gain = 2.0, .state = dfc::Feedback::Th1};  // paper/extra/dfc_compare.toml

}  // namespace

TEST(Dfc, UncontrolledGaitBeyondTheFlipIsUnstable) {
  const auto& g = unstable_gait();
  ASSERT_TRUE(g.fp.converged);
  EXPECT_GT(g.fp.spectral_radius(), 1.0);
  EXPECT_LT(g.fp.multipliers[0].real(), -1.0);  // a flip: the multiplier left through −1
}

TEST(Dfc, ZeroGainIsTheUncontrolledStep) {
  const sim::Walker w = beyond_flip();
  const Vec3 x = unstable_gait().fp.x + Vec3(0.01, 0.0, -0.01);
  const auto st = dfc::controlled_step(w, {.gain = 0.0}, x, x - Vec3::Constant(0.1));
  const MapStep m = poincare_map(w, x);
  ASSERT_TRUE(st.map.next && m.next);
  EXPECT_EQ(*st.map.next, *m.next);
  EXPECT_EQ(st.amplitude, 1.35);
}

TEST(Dfc, ControlledFixedPointIsTheUncontrolledOne) {
  const auto& g = unstable_gait();
  const auto fp = dfc::find_controlled_gait(beyond_flip(), kControl, g.fp.x + Vec3(0.003, -0.004, 0.002));
  ASSERT_TRUE(fp.converged);
  const double d =
      std::max((fp.x.head<3>() - g.fp.x).cwiseAbs().maxCoeff(), (fp.x.tail<3>() - g.fp.x).cwiseAbs().maxCoeff());
  EXPECT_LE(d, 1e-9);
  EXPECT_LT(fp.spectral_radius(), 1.0);  // and the control makes it stable
}

TEST(Dfc, AugmentedMultipliersMatchFiniteDifferences) {
  const auto& g = unstable_gait();
  const sim::Walker w = beyond_flip(kNewtonTolerance);
  dfc::Vec6 z;
  z << g.fp.x, g.fp.x;
  const auto exact = dfc::controlled_map_with_jacobian(w, kControl, z);
  ASSERT_TRUE(exact);
  auto P = [&](const dfc::Vec6& at) { return dfc::controlled_map(w, kControl, at); };
  const auto fd = jacobian<6>(P, z, 1e-3);
  ASSERT_TRUE(fd);
  EXPECT_LT((exact->jacobian - *fd).cwiseAbs().maxCoeff(), 1e-6);
  const auto me = multipliers_of<6>(exact->jacobian), mf = multipliers_of<6>(*fd);
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(me[i] - mf[i]), 1e-5) << i;
  // The linearisation's shortcut (∂P/∂s and ∂P/∂A_m once, any gain) agrees with the full step's.
  const auto lin = dfc::linearise(w, g.fp.x);
  ASSERT_TRUE(lin);
  EXPECT_LT((dfc::augmented_jacobian(lin->Ps, lin->PA, kControl) - exact->jacobian).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Dfc, StabilisingGainEdgesAreWhereTheRadiusIsOne) {
  const auto& g = unstable_gait();
  const auto lin = dfc::linearise(beyond_flip(), g.fp.x);
  ASSERT_TRUE(lin);
  const auto iv = dfc::stabilising_gains(*lin, dfc::Feedback::Th1, -4.0, 10.0, 141);
  ASSERT_EQ(iv.size(), 1u);
  EXPECT_LT(iv[0].lo, kControl.gain);
  EXPECT_GT(iv[0].hi, kControl.gain);
  for (double K : {iv[0].lo, iv[0].hi}) {
    EXPECT_LT(dfc::controlled_radius(*lin, {.gain = K, .state = dfc::Feedback::Th1}), 1.0);
    EXPECT_GE(dfc::controlled_radius(*lin, {.gain = K + (K == iv[0].lo ? -1e-8 : 1e-8), .state = dfc::Feedback::Th1}),
              1.0 - 1e-6);
  }
}

TEST(Dfc, ControlledWalkConvergesWhereTheUncontrolledDoublesItsPeriod) {
  const auto& g = unstable_gait();
  const sim::Walker w = beyond_flip(kNewtonTolerance);
  const Vec3 start = g.fp.x + Vec3::Constant(0.01);
  const auto unc = dfc::controlled_walk(w, {.gain = 0.0}, start, 150);
  const auto ctl = dfc::controlled_walk(w, kControl, start, 150);
  ASSERT_EQ(unc.states.size(), 151u);
  ASSERT_EQ(ctl.states.size(), 151u);
  const auto n = unc.states.size() - 1;
  EXPECT_GT((unc.states[n] - unc.states[n - 1]).cwiseAbs().maxCoeff(), 1e-2);  // two distinct steps
  EXPECT_LT((unc.states[n] - unc.states[n - 2]).cwiseAbs().maxCoeff(), 1e-6);  // repeating with period 2
  EXPECT_LE((ctl.states[n] - g.fp.x).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Bifurcation, PeriodTwoPointsMapIntoEachOther) {
  const sim::Walker w = beyond_flip(kNewtonTolerance);
  const auto& g = unstable_gait();
  const auto orb = bif::find_orbit(w, g.fp.x + Vec3(0.03, -0.02, 0.0), 2);
  ASSERT_TRUE(orb);
  const Vec3 a = orb->points[0], b = orb->points[1];
  EXPECT_GT((a - b).cwiseAbs().maxCoeff(), 1e-2);
  EXPECT_LT((*poincare_map(w, a).next - b).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((*poincare_map(w, b).next - a).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(orb->stable());
}

TEST(Bifurcation, OrbitDiagramAtTheNominalAmplitudeIsThePaperFixedPoint) {
  bif::OrbitOptions o;
  o.transient = 200;
  o.record = 16;
  const auto v = bif::orbit_diagram(BipedParams{}, ReferenceParams{}, SweepParam::Am, {1.2}, paper_fixed_point(),
                                    sim::SimOptions{}, o);
  ASSERT_EQ(v.size(), 1u);
  ASSERT_EQ(v[0].outcome, sim::Outcome::Walked);
  EXPECT_EQ(bif::orbit_period(v[0].points, 1e-6, 16), 1);
  for (const Vec3& x : v[0].points) EXPECT_LT((x - paper_fixed_point()).cwiseAbs().maxCoeff(), 5e-4);
  EXPECT_LT(v[0].lyapunov, 0.0);
}

TEST(Bifurcation, FirstFlipOfTheCascadeIsTheSweepsFlip) {
  // R = 0.50 m along A_m, scuffing ignored: Fig. 13's sweep puts the flip at 1.313 by
  // interpolation on its 0.01 grid; the cascade locates it to 1e-7.
  BipedParams b;
  b.R = 0.50;
  sim::SimOptions so;
  so.scuffing = sim::Scuffing::Ignored;
  const auto c = bif::follow_cascade(b, ReferenceParams{}, SweepParam::Am, sweep_grid(1.2, 1.36, 0.02), 0,
                                     paper_fixed_point(), so);
  ASSERT_GE(c.flips.size(), 1u);
  EXPECT_NEAR(c.flips[0].value, 1.313, 2e-3);
  ASSERT_GE(c.branches.size(), 2u);
  EXPECT_EQ(c.branches[1].period, 2);
  EXPECT_FALSE(c.branches[1].values.empty());
}

TEST(Bifurcation, PeriodOneBranchContinuedDownwardMeetsTheWalk) {
  // R = 0.55 m, scuffing ignored: the period-1 gait is stable from the nominal A_m = 1.2 down to
  // 1.0, where the continued walk settles on it; the Newton branch followed downward must agree.
  // Its leading multiplier there is 0.984 (near the fold below 1.0): the walk takes ~900 steps
  // to come within 1e-6.
  BipedParams b;
  b.R = 0.55;
  sim::SimOptions so;
  so.scuffing = sim::Scuffing::Ignored;
  const std::vector<double> grid = sweep_grid(1.0, 1.3, 0.1);
  const auto c = bif::follow_cascade(b, ReferenceParams{}, SweepParam::Am, grid, 2, paper_fixed_point(), so);
  ASSERT_FALSE(c.branches.empty());
  const bif::Branch& one = c.branches[0];
  ASSERT_GE(one.values.size(), 4u);
  EXPECT_NEAR(one.values.front().value, 1.0, 1e-12);
  EXPECT_EQ(one.below, "grid end");
  for (std::size_t k = 1; k < one.values.size(); ++k) EXPECT_GT(one.values[k].value, one.values[k - 1].value);
  EXPECT_TRUE(one.values.front().orbit.stable());
  bif::OrbitOptions o;
  o.transient = 900;
  o.record = 8;
  const auto walk = bif::orbit_diagram(b, ReferenceParams{}, SweepParam::Am, grid, paper_fixed_point(), so, o);
  ASSERT_EQ(walk[0].outcome, sim::Outcome::Walked);
  for (const Vec3& x : walk[0].points) EXPECT_LE((x - one.values.front().orbit.points[0]).cwiseAbs().maxCoeff(), 1e-6);
}
