// The telescopic-leg biped's equations against its own energy and momentum.
#include <gtest/gtest.h>

#include <cmath>

#include "model/telescopic_biped.hpp"

using namespace kneewalk;

namespace {
const TelescopicParams P{};
const TelescopicReference REF{0.1, 0.6};

// RK4 of (θ, θ̇) with b2 from eq. (2); returns the energy change and the actuator work.
struct Trace {
  double dE, W;
};
Trace integrate(const TelescopicParams& p, const TelescopicReference& ref, Vec2d th, Vec2d dth, double T) {
  const int n = 4000;
  const double h = T / n;
  const double E0 = telescopic_energy(p, th, dth, leg_reference(p, ref, 0.0));
  double W = 0.0;
  auto f = [&](double t, const Eigen::Vector4d& y) {
    const LegReference b = leg_reference(p, ref, t);
    const TelescopicMotion m = telescopic_motion(p, y.head<2>(), y.tail<2>(), b);
    Eigen::Matrix<double, 5, 1> d;
    d << y.tail<2>(), m.ddth, m.u * b.db;
    return d;
  };
  Eigen::Vector4d y;
  y << th, dth;
  for (int i = 0; i < n; ++i) {
    const double t = i * h;
    const auto k1 = f(t, y);
    const auto k2 = f(t + h / 2, y + h / 2 * k1.head<4>());
    const auto k3 = f(t + h / 2, y + h / 2 * k2.head<4>());
    const auto k4 = f(t + h, y + h * k3.head<4>());
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4).head<4>();
    W += h / 6 * (k1[4] + 2 * k2[4] + 2 * k3[4] + k4[4]);
  }
  return {telescopic_energy(p, y.head<2>(), y.tail<2>(), leg_reference(p, ref, T)) - E0, W};
}
}  // namespace

TEST(TelescopicModel, ReferenceFollowsEquationTwo) {
  const LegReference a = leg_reference(P, REF, 0.3);
  EXPECT_NEAR(a.b, P.b1 - REF.Am, 1e-15);
  EXPECT_NEAR(a.db, 0.0, 1e-12);
  const LegReference z = leg_reference(P, REF, 0.6);
  EXPECT_EQ(z.b, P.b1);
  // Derivatives against central differences.
  const double t = 0.17, h = 1e-6;
  EXPECT_NEAR(leg_reference(P, REF, t).db, (leg_reference(P, REF, t + h).b - leg_reference(P, REF, t - h).b) / (2 * h),
              1e-7);
  EXPECT_NEAR(leg_reference(P, REF, t).ddb,
              (leg_reference(P, REF, t + h).db - leg_reference(P, REF, t - h).db) / (2 * h), 1e-6);
}

TEST(TelescopicModel, MassMatrixIsSymmetricPositiveDefinite) {
  const TelescopicMotion m = telescopic_motion(P, {0.2, -0.3}, {1.0, -0.5}, {0.45, 0.1, 0.0});
  EXPECT_NEAR(m.M(0, 1), m.M(1, 0), 1e-14);
  EXPECT_GT(m.M.determinant(), 0.0);
  EXPECT_GT(m.M(0, 0), 0.0);
}

TEST(TelescopicModel, PassiveMotionConservesEnergy) {
  const TelescopicReference passive{0.0, 0.6};
  const Trace r = integrate(P, passive, {-0.2, 0.2}, {1.0, 0.3}, 0.6);
  EXPECT_NEAR(r.dE, 0.0, 1e-9);
  EXPECT_NEAR(r.W, 0.0, 1e-15);
}

TEST(TelescopicModel, EnergyChangeEqualsActuatorWork) {
  for (double T : {0.3, 0.6}) {
    const Trace r = integrate(P, REF, {-0.2, 0.2}, {1.0, 0.3}, T);
    EXPECT_GT(std::abs(r.W), 1e-3);
    EXPECT_NEAR(r.dE, r.W, 1e-8) << "T = " << T;
  }
}

TEST(TelescopicModel, HeelStrikeInvariants) {
  const Vec2d th{0.2, -0.2}, dth{0.9, 0.6};
  const TelescopicHeelStrike hs = telescopic_heel_strike(P, th, dth, 0.3);
  // Constraints after the strike: the new stance foot at rest.
  EXPECT_LT((telescopic_impact_jacobian(P, hs.q) * hs.dq_plus).norm(), 1e-13);
  // No energy gain.
  const double K0 = telescopic_extended_kinetic_energy(P, hs.q, hs.dq_minus);
  const double K1 = telescopic_extended_kinetic_energy(P, hs.q, hs.dq_plus);
  EXPECT_LT(K1, K0);
  EXPECT_NEAR(K0, telescopic_kinetic_energy(P, th, dth, {P.b1, 0, 0}), 1e-12);
  // Angular momentum about the striking foot conserved.
  const Vec2 contact{hs.x_foot, 0.0};
  EXPECT_NEAR(telescopic_angular_momentum(P, hs.q, hs.dq_minus, contact),
              telescopic_angular_momentum(P, hs.q, hs.dq_plus, contact), 1e-12);
  // Legs exchanged, and the reduced state reproduces the extended velocities.
  EXPECT_EQ(hs.th[0], th[1]);
  EXPECT_EQ(hs.th[1], th[0]);
  EXPECT_NEAR(hs.x_foot, 0.3 + 2 * std::sin(0.2), 1e-14);
  EXPECT_NEAR(telescopic_kinetic_energy(P, hs.th, hs.dth, {P.b1, 0, 0}), K1, 1e-12);
}

TEST(TelescopicModel, InvalidParametersThrow) {
  TelescopicParams p;
  p.b1 = 1.2;
  EXPECT_THROW(p.validate(), ParameterError);
  EXPECT_THROW((TelescopicReference{-0.1, 0.6}).validate(), ParameterError);
}
