// Gait optimisation: the eq. (4) optimum against Section 6.2's grid minima, the two
// solvers against each other, every optimum against an independent 100-step walk, and the
// Bézier family's end conditions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/optimize.hpp"
#include "study/optimize.hpp"

using namespace kneewalk;
using namespace kneewalk::analysis;

namespace {

// T_set fixed at 0.8 s, R = 0.5 m (Table I), (A_m, δ) free, both solvers from the paper's start.
const study::optimize::Result& section62() {
  static const study::optimize::Result r = [] {
    study::optimize::Config c;
    c.free = {true, false, true};
    c.starts = 1;
    return study::optimize::run(c);
  }();
  return r;
}

const GaitPoint& best(const study::optimize::Result& r, const study::optimize::Best& b) {
  EXPECT_GE(b.run, 0);
  return *r.runs[b.run].optimum.best;
}

double mu_at(double Am, double delta) {
  sim::WalkerInputs m;
  m.ref = {Am, 0.8, delta};
  const std::optional<GaitPoint> g = gait_point(m, paper_fixed_point(), 200);
  EXPECT_TRUE(g);
  return g ? g->descriptors.specific_resistance : NAN;
}

}  // namespace

// Section 6.2's grid minima at T_set = 0.8 s, R = 0.5 m: A_m = 1.08 rad (δ = 0.2 s, Fig. 13, ours)
// and δ = 0.22 s (A_m = 1.2 rad, Fig. 14). Both are points of the (A_m, δ) plane the optimiser
// searches, so its μ must lie at or below theirs; it lies near them in A_m and δ.
TEST(Optimize, Eq4OptimumAtOrBelowSection62GridMinima) {
  const study::optimize::Result& r = section62();
  const GaitPoint& g = best(r, r.slsqp);
  const double mu = g.descriptors.specific_resistance, mu_am = mu_at(1.08, 0.2), mu_delta = mu_at(1.2, 0.22);
  std::printf(
      "optimum Am %.5f delta %.5f mu %.6f (paper %.6f); grid minima mu %.6f (Am 1.08), %.6f (delta 0.22); "
      "%d + %d gaits located, %.2f s\n",
      g.ref.Am, g.ref.delta, mu, r.paper.descriptors.specific_resistance, mu_am, mu_delta,
      r.runs[0].optimum.evaluations, r.runs[1].optimum.evaluations, r.seconds);
  EXPECT_LE(mu, mu_am + 1e-9);
  EXPECT_LE(mu, mu_delta + 1e-9);
  EXPECT_NEAR(g.ref.Am, 1.09, 0.10);
  EXPECT_NEAR(g.ref.delta, 0.21, 0.05);
  EXPECT_EQ(g.ref.Tset, 0.8);
}

// SLSQP (exact sensitivities) and COBYLA (no derivatives) from the same start agree to the
// solvers' tolerance.
TEST(Optimize, SolversAgreeOnTheEq4Optimum) {
  const study::optimize::Result& r = section62();
  const GaitPoint &a = best(r, r.slsqp), &b = best(r, r.cobyla);
  EXPECT_NEAR(a.ref.Am, b.ref.Am, 1e-3);
  EXPECT_NEAR(a.ref.delta, b.ref.delta, 1e-3);
  EXPECT_NEAR(a.descriptors.specific_resistance, b.descriptors.specific_resistance,
              1e-5 * a.descriptors.specific_resistance);
}

// Each reported optimum keeps every limit over 100 steps walked with the recording tolerances.
TEST(Optimize, ConstraintsHoldOverAHundredSteps) {
  const study::optimize::Result& r = section62();
  for (const study::optimize::Best* b : {&r.slsqp, &r.cobyla}) {
    const Verification& v = b->verification;
    EXPECT_EQ(v.steps, 100);
    EXPECT_TRUE(v.holds) << "margin " << v.min_settling_margin << " clearance " << v.min_clearance << " torque "
                         << v.max_torque << " multiplier " << v.multiplier_estimate;
    EXPECT_LT(v.drift, 1e-6);
  }
}

// The Bézier flexion starts and ends straight and at rest: f = ḟ = 0 at 0 and T_set, and its
// derivatives are those of f (central differences).
TEST(Optimize, BezierFlexionEndsStraightAndAtRest) {
  const std::vector<double> c{0.3, 1.1, 1.4, 0.9, 0.2};
  const double T = 0.8, h = 1e-6;
  for (double t : {0.0, T}) {
    const KneeReference f = bezier_reference_t(c, T, t);
    EXPECT_EQ(f.f, 0.0);
    EXPECT_NEAR(f.df, 0.0, 1e-14);
  }
  for (double t : {0.1, 0.37, 0.6}) {
    const KneeReference f = bezier_reference_t(c, T, t), a = bezier_reference_t(c, T, t + h),
                        b = bezier_reference_t(c, T, t - h);
    EXPECT_NEAR(f.df, (a.f - b.f) / (2 * h), 1e-7);
    EXPECT_NEAR(f.ddf, (a.df - b.df) / (2 * h), 1e-6);
  }
}

// The Bézier start shaped like eq. (4)'s nominal reference: ordinates ≥ 0, the same peak, and
// within half the amplitude of it everywhere (a control polygon lags a peaked curve: measured
// 0.45 rad of 1.2).
TEST(Optimize, BezierStartFromTheNominalReference) {
  const ReferenceParams nominal;
  ReferenceParams fit = nominal;
  fit.delta = 0.0;
  fit.shape = fit_shape(nominal, 5);
  double worst = 0.0, peak = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double t = nominal.Tset * i / 200;
    worst = std::max(worst, std::abs(knee_reference(fit, t).f - knee_reference(nominal, t).f));
    peak = std::max(peak, knee_reference(fit, t).f);
  }
  std::printf("Bezier start %g %g %g %g %g: peak %.6f, worst deviation %.4f rad\n", fit.shape[0], fit.shape[1],
              fit.shape[2], fit.shape[3], fit.shape[4], peak, worst);
  for (double c : fit.shape) EXPECT_GE(c, 0.0);
  EXPECT_NEAR(peak, nominal.Am, 1e-3);
  EXPECT_LT(worst, 0.5 * nominal.Am);
}
