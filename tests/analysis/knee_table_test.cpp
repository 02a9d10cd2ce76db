// Walking with a sampled knee flexion: a table of the paper's own eq. (4) through the periodic
// spline walks to the paper's gait, with the exact Jacobian and sensitivities of the spline.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "analysis/gait.hpp"
#include "analysis/optimize.hpp"
#include "model/knee_table.hpp"

namespace kneewalk {
namespace {

// Eq. (4) of `ref` at n equally spaced times over [0, T_set], stretched to `period`.
ReferenceParams eq4_table(int n, double period = ReferenceParams{}.Tset) {
  const ReferenceParams ref;
  std::vector<double> t(n), f(n);
  for (int i = 0; i < n; ++i) {
    t[i] = period * i / (n - 1);
    f[i] = i == n - 1 ? 0.0 : knee_reference(ref, ref.Tset * i / (n - 1)).f;
  }
  t.back() = period;
  ReferenceParams r;
  r.delta = 0.0;
  r.Tset = period;
  r.table = std::make_shared<const KneeTable>(t, f);
  return r;
}

analysis::GaitFixedPoint gait_of(const ReferenceParams& ref) {
  const sim::Walker w(BipedParams{}, ref);
  return analysis::find_gait(w, analysis::paper_fixed_point());
}

// The fixed point converges to eq. (4)'s at the spline's fourth order as the samples get
// denser (a wrong derivative or a knot straddled by a stepper step breaks the order, or Newton);
// at 161 samples (5 ms apart) it lies within the printed resolution of the paper's, as eq. (4)'s.
TEST(KneeTableGait, SampledEq4WalksToThePapersFixedPoint) {
  const analysis::GaitFixedPoint eq4 = gait_of(ReferenceParams{});
  ASSERT_TRUE(eq4.fp.converged);
  double previous = 0.0;
  for (int n : {41, 81, 161}) {
    const analysis::GaitFixedPoint g = gait_of(eq4_table(n));
    ASSERT_TRUE(g.fp.converged) << n << " samples";
    const double error = (g.fp.x - eq4.fp.x).cwiseAbs().maxCoeff();
    std::cout << n << " samples: |x* - x*(eq. 4)| = " << error << "\n";
    if (previous > 0.0) {
      EXPECT_GT(previous / error, 8.0) << n << " samples";  // 16 at fourth order
    }
    previous = error;
    if (n == 161) {
      const Vec3 printed = analysis::paper_fixed_point();
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(g.fp.x[i], printed[i], 5e-5) << i;
    }
  }
}

// The exact Jacobian (variational equations through the spline) against central differences
// of the map.
TEST(KneeTableGait, ExactJacobianMatchesDifferences) {
  const ReferenceParams ref = eq4_table(41);
  const sim::Walker w(BipedParams{}, ref);
  const analysis::GaitFixedPoint g = analysis::find_gait(w, analysis::paper_fixed_point());
  ASSERT_TRUE(g.fp.converged);
  const double e = 1e-6;
  for (int j = 0; j < 3; ++j) {
    Vec3 a = g.fp.x, b = g.fp.x;
    a[j] += e;
    b[j] -= e;
    const Vec3 column = (*analysis::poincare_map(w, a).next - *analysis::poincare_map(w, b).next) / (2 * e);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(g.fp.jacobian(i, j), column[i], 1e-6) << i << "," << j;
  }
}

// d/dT_set stretches the table in time: against the fixed points of tables stretched by ±e. The
// spline arrives at T_set with f̈ ≠ 0, so this holds only with the lock's saltation. The lock
// itself is taken as the identity (ḟ = 0 there); at 81 samples the spline's end slope is 8e-6
// rad/s, which leaves a relative error of that order. A_m and δ are not parameters of a table:
// their columns vanish.
TEST(KneeTableGait, TsetSensitivityStretchesTheTable) {
  const int n = 81;
  const ReferenceParams ref = eq4_table(n);
  const sim::Walker w(BipedParams{}, ref);
  const analysis::GaitFixedPoint g = analysis::find_gait(w, analysis::paper_fixed_point());
  const auto s = analysis::gait_sensitivities(w, g);
  ASSERT_TRUE(s);
  const double e = 1e-5;
  const Vec3 column = (gait_of(eq4_table(n, ref.Tset + e)).fp.x - gait_of(eq4_table(n, ref.Tset - e)).fp.x) / (2 * e);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s->fixed_point(i, 1), column[i], 1e-5 * std::abs(column[i]) + 1e-7) << i;
    EXPECT_EQ(s->fixed_point(i, 0), 0.0);
    EXPECT_EQ(s->fixed_point(i, 2), 0.0);
  }
}

// The Bézier flexion arrives at T_set with f̈ = N(N − 1) c_m / T_set² ≠ 0 as well: its T_set
// column against the fixed points at T_set ± e.
TEST(KneeTableGait, BezierTsetSensitivityHasTheLocksSaltation) {
  ReferenceParams ref;
  ref.shape = analysis::fit_shape(ref, 5);
  ref.delta = 0.0;
  const sim::Walker w(BipedParams{}, ref);
  const analysis::GaitFixedPoint g = analysis::find_gait(w, analysis::paper_fixed_point());
  ASSERT_TRUE(g.fp.converged);
  const auto s = analysis::gait_sensitivities(w, g);
  ASSERT_TRUE(s);
  const double e = 1e-5;
  ReferenceParams longer = ref, shorter = ref;
  longer.Tset += e;
  shorter.Tset -= e;
  const Vec3 column = (gait_of(longer).fp.x - gait_of(shorter).fp.x) / (2 * e);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s->fixed_point(i, 1), column[i], 1e-5 * std::abs(column[i]) + 1e-7) << i;
}

}  // namespace
}  // namespace kneewalk
