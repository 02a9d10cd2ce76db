// The paper's steady gait (Section 6.3) and the Poincaré analysis around it.
#include <gtest/gtest.h>

#include "analysis/gait.hpp"

using namespace kneewalk;
using namespace kneewalk::analysis;

namespace {
const GaitFixedPoint& nominal() {
  static const GaitFixedPoint g = [] {
    const sim::Walker w(BipedParams{}, ReferenceParams{});
    return find_gait(w, {-0.25, 1.1, 0.93});
  }();
  return g;
}
}  // namespace

TEST(Gait, FixedPointMatchesPrintToFourDecimals) {
  const auto& g = nominal();
  ASSERT_TRUE(g.fp.converged);
  const sim::JointState s = sim::from_section(g.fp.x);
  const double printed[6] = {-0.2548, 0.2548, 0.2548, 1.0992, 0.9299, 0.9299};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.th[i], printed[i], 5e-4) << "theta" << i + 1;
    EXPECT_NEAR(s.dth[i], printed[3 + i], 5e-4) << "dtheta" << i + 1;
  }
}

TEST(Gait, FixedPointIsPeriodOneAndStable) {
  const auto& g = nominal();
  ASSERT_TRUE(g.fp.converged);
  EXPECT_LT(g.fp.residual, 1e-10);
  EXPECT_TRUE(g.fp.stable());
  EXPECT_LT(g.fp.spectral_radius(), 1.0);
  EXPECT_GT(g.fp.spectral_radius(), 0.8);  // slow convergence, as the paper's long transient
  EXPECT_GE(g.step.duration, ReferenceParams{}.Tset);
  EXPECT_NEAR(g.step.duration, 0.872, 1e-3);
}

TEST(Gait, JacobianIsAccurate) {
  // Two different difference steps agree: truncation and integration noise are both small.
  const auto& g = nominal();
  sim::SimOptions opt;
  opt.tol.abs = opt.tol.rel = kNewtonTolerance;
  opt.measure_work = false;
  const sim::Walker w(BipedParams{}, ReferenceParams{}, opt);
  auto P = [&](const Vec3& x) { return poincare_map(w, x).next; };
  const auto J1 = jacobian<3>(P, g.fp.x, 4e-4), J2 = jacobian<3>(P, g.fp.x, 1e-3);
  ASSERT_TRUE(J1 && J2);
  EXPECT_LT((*J1 - *J2).cwiseAbs().maxCoeff(), 2e-7);
}

TEST(Gait, WalkingFromNearTheFixedPointConvergesToIt) {
  const auto& g = nominal();
  const sim::Walker w(BipedParams{}, ReferenceParams{});
  Vec3 x = g.fp.x + Vec3(0.005, -0.02, 0.02);
  for (int i = 0; i < 150; ++i) {
    const MapStep m = poincare_map(w, x);
    ASSERT_TRUE(m.next) << "step " << i << ": " << sim::to_string(m.step.outcome);
    x = *m.next;
  }
  EXPECT_LT((x - g.fp.x).norm(), 1e-5);
}

TEST(Gait, DescriptorsAreConsistent) {
  const auto& g = nominal();
  const GaitDescriptors d = describe(BipedParams{}, g.step);
  EXPECT_NEAR(d.speed, d.step_length / d.step_period, 1e-12);
  EXPECT_GT(d.step_length, 0.3);
  EXPECT_GT(d.specific_resistance, 0.0);
  EXPECT_GT(d.clearance, 0.0);  // the foot clears the ground at mid-swing (Fig. 10(e))
  EXPECT_FALSE(d.scuffed);
  // Energy balance over a period: the net knee work equals the heel-strike loss. |work| bounds it.
  EXPECT_GE(d.knee_work, d.impact_loss);
}

TEST(Gait, NoGaitReportsTheFailingOutcome) {
  ReferenceParams ref;
  ref.Am = 0.3;  // far too little pumping
  const sim::Walker w(BipedParams{}, ref);
  const GaitFixedPoint g = settle_and_find_gait(w, paper_fixed_point(), 50);
  EXPECT_FALSE(g.fp.converged);
  EXPECT_NE(g.failure, sim::Outcome::Walked);
}
