// Physics checks of the derived model: structure of M, agreement with the printed Appendix A
// (C12 corrected), and energy balance along the flow.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "model/kneed_biped.hpp"

using namespace kneewalk;

namespace {

// Appendix A as printed, with C12 read as in paper/READING.md.
struct Printed {
  Mat3 M, C;
  Vec3 g;
};
Printed appendix_a(const BipedParams& P, const Vec3& th, const Vec3& dth) {
  const double m1 = P.m1(), m2 = P.m2, m3 = P.m3, mH = P.mH, r1 = P.r1(), r2 = P.r2, r3 = P.r3, a2 = P.a2, l = P.l,
               R = P.R, I = P.I(), g = P.g;
  const double t1 = th[0], t2 = th[1], t3 = th[2];
  const double msum = mH + m2 + m3, k2 = m2 * r2 + m3 * a2;
  Printed p;
  p.M(0, 0) = m1 * (R * R + (r1 - R) * (r1 - R)) + 2 * m1 * R * (r1 - R) * std::cos(t1) +
              msum * ((R * R + (l - R) * (l - R)) + 2 * R * (l - R) * std::cos(t1)) + I;
  p.M(0, 1) = -k2 * (l - R) * std::cos(t1 - t2) - k2 * R * std::cos(t2);
  p.M(0, 2) = -m3 * r3 * (l - R) * std::cos(t1 - t3) - m3 * R * r3 * std::cos(t3);
  p.M(1, 1) = m2 * r2 * r2 + m3 * a2 * a2;
  p.M(1, 2) = m3 * a2 * r3 * std::cos(t2 - t3);
  p.M(2, 2) = m3 * r3 * r3;
  p.M(1, 0) = p.M(0, 1);
  p.M(2, 0) = p.M(0, 2);
  p.M(2, 1) = p.M(1, 2);
  p.C(0, 0) = (-m1 * R * (r1 - R) - msum * R * (l - R)) * dth[0] * std::sin(t1);
  p.C(0, 1) = k2 * (-(l - R) * std::sin(t1 - t2) + R * std::sin(t2)) * dth[1];
  p.C(0, 2) = (-m3 * r3 * (l - R) * std::sin(t1 - t3) + m3 * R * r3 * std::sin(t3)) * dth[2];
  p.C(1, 0) = k2 * (l - R) * std::sin(t1 - t2) * dth[0];
  p.C(1, 1) = 0;
  p.C(1, 2) = m3 * a2 * r3 * std::sin(t2 - t3) * dth[2];
  p.C(2, 0) = m3 * (l - R) * r3 * std::sin(t1 - t3) * dth[0];
  p.C(2, 1) = -m3 * a2 * r3 * std::sin(t2 - t3) * dth[1];
  p.C(2, 2) = 0;
  p.g[0] = -g * (m1 * (r1 - R) + msum * (l - R)) * std::sin(t1);
  p.g[1] = g * k2 * std::sin(t2);
  p.g[2] = g * m3 * r3 * std::sin(t3);
  return p;
}

struct RandomStates {
  std::mt19937 rng{12345};
  std::uniform_real_distribution<double> ang{-1.2, 1.2}, vel{-3.0, 3.0};
  Vec3 angles() { return {ang(rng), ang(rng), ang(rng)}; }
  Vec3 rates() { return {vel(rng), vel(rng), vel(rng)}; }
};

}  // namespace

TEST(Model, MassMatrixIsSymmetricPositiveDefinite) {
  const KneedBiped model(BipedParams{});
  RandomStates rs;
  for (int i = 0; i < 200; ++i) {
    const Mat3 M = dynamics(model, rs.angles(), Vec3::Zero()).M;
    EXPECT_LT((M - M.transpose()).norm(), 1e-14);
    Eigen::SelfAdjointEigenSolver<Mat3> es(M);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  }
}

TEST(Model, MatchesPrintedAppendixAWithCorrectedC12) {
  RandomStates rs;
  for (const double R : {0.45, 0.5, 0.55}) {
    BipedParams P;
    P.R = R;
    const KneedBiped model(P);
    for (int i = 0; i < 100; ++i) {
      const Vec3 th = rs.angles(), dth = rs.rates();
      const Printed ref = appendix_a(P, th, dth);
      const Dynamics d = dynamics(model, th, dth);
      EXPECT_LT((d.M - ref.M).norm(), 1e-12);
      EXPECT_LT((coriolis_matrix(model, th, dth) - ref.C).norm(), 1e-12);
      EXPECT_LT((d.h - ref.C * dth).norm(), 1e-11);
      EXPECT_LT((d.g - ref.g).norm(), 1e-11);
    }
  }
}

TEST(Model, PrintedC12AsGarbledWouldDisagree) {
  // Guards the test above against being vacuous: the misprinted C12 is a different function.
  const KneedBiped model(BipedParams{});
  const BipedParams& P = model.params();
  const Vec3 th{0.3, -0.2, 0.4}, dth{1.0, -0.5, 0.7};
  const double k2 = P.m2 * P.r2 + P.m3 * P.a2;
  const double garbled = k2 * (-P.l - P.R) * std::sin(th[0] - th[1]) + P.R * std::sin(th[1]) * dth[1];
  EXPECT_GT(std::abs(coriolis_matrix(model, th, dth)(0, 1) - garbled), 1e-3);
}

TEST(Model, MdotMinusTwoCIsSkewSymmetric) {
  const KneedBiped model(BipedParams{});
  RandomStates rs;
  for (int i = 0; i < 50; ++i) {
    const Vec3 th = rs.angles(), dth = rs.rates();
    const double h = 1e-6;
    const Mat3 Mdot =
        (dynamics(model, th + h * dth, Vec3::Zero()).M - dynamics(model, th - h * dth, Vec3::Zero()).M) / (2 * h);
    const Mat3 N = Mdot - 2 * coriolis_matrix(model, th, dth);
    EXPECT_LT((N + N.transpose()).norm(), 1e-7);
  }
}

TEST(Model, GravityIsGradientOfPotential) {
  const KneedBiped model(BipedParams{});
  RandomStates rs;
  for (int i = 0; i < 50; ++i) {
    const Vec3 th = rs.angles();
    const Vec3 g = dynamics(model, th, Vec3::Zero()).g;
    for (int j = 0; j < 3; ++j) {
      Vec3 e = Vec3::Zero();
      e[j] = 1e-6;
      const double dV = (potential_energy(model, th + e) - potential_energy(model, th - e)) / 2e-6;
      EXPECT_NEAR(g[j], dV, 1e-6);
    }
  }
}

TEST(Model, KineticEnergyFromPointMassVelocities) {
  // Kinetic energy from finite-difference velocities of the kinematics, independent of M.
  const KneedBiped model(BipedParams{});
  const BipedParams& P = model.params();
  RandomStates rs;
  for (int i = 0; i < 20; ++i) {
    const Vec3 th = rs.angles(), dth = rs.rates();
    const double h = 1e-6;
    const Kinematics a = kinematics(model, th + h * dth), b = kinematics(model, th - h * dth);
    auto ke = [&](Vec2 pa, Vec2 pb, double m) {
      const double vx = (pa.x - pb.x) / (2 * h), vz = (pa.z - pb.z) / (2 * h);
      return 0.5 * m * (vx * vx + vz * vz);
    };
    const double T = ke(a.stance_com, b.stance_com, P.m1()) + ke(a.hip, b.hip, P.mH) +
                     ke(a.thigh_mass, b.thigh_mass, P.m2) + ke(a.shank_mass, b.shank_mass, P.m3) +
                     0.5 * P.I() * dth[0] * dth[0];
    EXPECT_NEAR(kinetic_energy(model, th, dth), T, 1e-6);
  }
}

TEST(Model, ReferenceIsSmoothAndPeaksAtAmplitude) {
  const ReferenceParams r;
  EXPECT_DOUBLE_EQ(knee_reference(r, 0.1).f, 0.0);
  const double mid = r.delta + (r.Tset - r.delta) / 2;
  EXPECT_NEAR(knee_reference(r, mid).f, r.Am, 1e-12);
  EXPECT_NEAR(knee_reference(r, mid).df, 0.0, 1e-12);
  // f, f' and f'' vanish at both ends: the knee bends from and locks at rest.
  for (double t : {r.delta, r.Tset}) {
    const KneeReference k = knee_reference(r, t);
    EXPECT_NEAR(k.f, 0.0, 1e-12);
    EXPECT_NEAR(k.df, 0.0, 1e-12);
    EXPECT_NEAR(k.ddf, 0.0, 1e-9);
  }
  // Derivatives agree with finite differences.
  const double t = 0.37, h = 1e-6;
  EXPECT_NEAR(knee_reference(r, t).df, (knee_reference(r, t + h).f - knee_reference(r, t - h).f) / (2 * h), 1e-7);
  EXPECT_NEAR(knee_reference(r, t).ddf, (knee_reference(r, t + h).df - knee_reference(r, t - h).df) / (2 * h), 1e-6);
}

TEST(Model, ConstrainedMotionSatisfiesEquationOfMotion) {
  const KneedBiped model(BipedParams{});
  const ReferenceParams r;
  RandomStates rs;
  for (int i = 0; i < 50; ++i) {
    const Vec3 a = rs.angles(), v = rs.rates();
    const KneeReference f = knee_reference(r, 0.25 + 0.5 * i / 50.0);
    const ConstrainedMotion cm = constrained_motion(model, a[0], a[1], v[0], v[1], f);
    const Vec3 th = full_angles(a[0], a[1], f.f), dth{v[0], v[1], v[1] + f.df};
    const Vec3 ddth{cm.ddth1, cm.ddth2, cm.ddth2 + f.ddf};
    const Dynamics d = dynamics(model, th, dth);
    const Vec3 S(0.0, -1.0, 1.0);
    EXPECT_LT((d.M * ddth + d.h + d.g - S * cm.u).norm(), 1e-9);
  }
}

TEST(Model, ClosedFormDynamicsEqualsThePointMassSums) {
  // The simulator's closed-form M, h, g against the sums over the point masses they were reduced
  // from, for Table I and a reshaped biped (foot centre above the knee, heavier thigh).
  BipedParams other = with_thigh_length(BipedParams{}, 0.55);
  other.R = 0.5;
  other.m2 = 3.0;
  other.mH = 1.0;
  for (const BipedParams& p : {BipedParams{}, other}) {
    const KneedBiped model(p);
    RandomStates rs;
    for (int i = 0; i < 100; ++i) {
      const Vec3 a = rs.angles(), v = rs.rates();
      const double th[3] = {a[0], a[1], a[2]}, dth[3] = {v[0], v[1], v[2]};
      const DynamicsT<double> pm = dynamics_t(model, th, dth), cf = dynamics_closed_t(model, th, dth);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(cf.M[r][c], pm.M[r][c], 1e-13) << r << c;
        EXPECT_NEAR(cf.h[r], pm.h[r], 1e-12) << r;
        EXPECT_NEAR(cf.g[r], pm.g[r], 1e-12) << r;
      }
    }
  }
}

TEST(Model, KneeImpactLocksTheKneeAndLosesEnergy) {
  const KneedBiped model(BipedParams{});
  const Vec3 th{0.2, -0.1, 0.3}, dth{1.0, -0.5, 1.5};
  const Vec3 after = knee_impact(model, th, dth);
  EXPECT_NEAR(after[1], after[2], 1e-12);
  EXPECT_LT(kinetic_energy(model, th, after), kinetic_energy(model, th, dth));
  // With zero relative velocity the impact changes nothing.
  const Vec3 locked{1.0, -0.5, -0.5};
  EXPECT_LT((knee_impact(model, th, locked) - locked).norm(), 1e-14);
}

TEST(Model, ClearanceIsSwingFootHeightAndVanishesAtSymmetricStraightLegs) {
  const KneedBiped model(BipedParams{});
  const Vec3 th{0.25, -0.25, -0.25};
  EXPECT_NEAR(clearance(model, th), 0.0, 1e-14);
  const Kinematics k = kinematics(model, {0.1, -0.3, 0.2});
  EXPECT_NEAR(clearance(model, {0.1, -0.3, 0.2}), k.swing_foot.z - model.params().R, 1e-14);
  EXPECT_NEAR(swing_foot_lead(model, {0.1, -0.3, 0.2}), k.swing_foot.x - k.stance_foot.x, 1e-14);
}
