#include "model/impact.hpp"

#include <array>
#include <cmath>

namespace kneewalk {

namespace {

// A leg's point masses relative to its foot centre: position = (x, z) + c1 e(θ_shank) + c2 e(θ_thigh).
struct LegMass {
  double m, c1, c2;
};
std::array<LegMass, 3> leg_masses(const BipedParams& p) {
  return {{{p.m3, p.a3 - p.r3 - p.R, 0.0},
           {p.m2, p.a3 - p.R, p.a2 - p.r2},
           {p.mH / 2.0, p.a3 - p.R, p.a2}}};
}

// Jacobian of one mass of leg `leg` (0 or 1) with respect to the 8 extended coordinates.
Eigen::Matrix<double, 2, 8> mass_jacobian(const LegMass& lm, const Vec8& q, int leg) {
  Eigen::Matrix<double, 2, 8> J = Eigen::Matrix<double, 2, 8>::Zero();
  const int o = 4 * leg;
  J(0, o) = 1.0;
  J(1, o + 1) = 1.0;
  J(0, o + 2) = lm.c1 * std::cos(q[o + 2]);
  J(1, o + 2) = -lm.c1 * std::sin(q[o + 2]);
  J(0, o + 3) = lm.c2 * std::cos(q[o + 3]);
  J(1, o + 3) = -lm.c2 * std::sin(q[o + 3]);
  return J;
}

Vec2 mass_position(const LegMass& lm, const Vec8& q, int leg) {
  const int o = 4 * leg;
  return {q[o] + lm.c1 * std::sin(q[o + 2]) + lm.c2 * std::sin(q[o + 3]),
          q[o + 1] + lm.c1 * std::cos(q[o + 2]) + lm.c2 * std::cos(q[o + 3])};
}

}  // namespace

Mat8 extended_mass_matrix(const KneedBiped& model, const Vec8& q) {
  const BipedParams& p = model.params();
  Mat8 M = Mat8::Zero();
  for (int leg = 0; leg < 2; ++leg)
    for (const auto& lm : leg_masses(p)) {
      const auto J = mass_jacobian(lm, q, leg);
      M.noalias() += lm.m * J.transpose() * J;
    }
  return M;
}

Mat68 impact_jacobian(const KneedBiped& model, const Vec8& q) {
  const BipedParams& p = model.params();
  const double s = p.a3 - p.R;
  Mat68 J = Mat68::Zero();
  // Foot 2 stays on the ground (z2 = R) and rolls (ẋ2 = R θ̇21), eq. (24).
  J(0, 5) = 1.0;
  J(1, 4) = 1.0;
  J(1, 6) = -p.R;
  // Hips joined, eq. (23) differentiated: hip from leg 1 minus hip from leg 2.
  for (int leg = 0; leg < 2; ++leg) {
    const double sign = leg == 0 ? 1.0 : -1.0;
    const int o = 4 * leg;
    J(2, o) = sign;
    J(2, o + 2) = sign * s * std::cos(q[o + 2]);
    J(2, o + 3) = sign * p.a2 * std::cos(q[o + 3]);
    J(3, o + 1) = sign;
    J(3, o + 2) = -sign * s * std::sin(q[o + 2]);
    J(3, o + 3) = -sign * p.a2 * std::sin(q[o + 3]);
  }
  // Knees locked, eq. (25).
  J(4, 2) = 1.0;
  J(4, 3) = -1.0;
  J(5, 6) = 1.0;
  J(5, 7) = -1.0;
  return J;
}

ExtendedState extend(const KneedBiped& model, const Vec3& th, const Vec3& dth, double x_foot) {
  const BipedParams& p = model.params();
  const Kinematics k = kinematics(model, th, x_foot);
  ExtendedState e;
  // Leg 1: the stance leg, rigid, its foot rolling.
  e.q << k.stance_foot.x, k.stance_foot.z, th[0], th[0], 0, 0, th[2], th[1];
  e.dq << p.R * dth[0], 0.0, dth[0], dth[0], 0, 0, dth[2], dth[1];
  // Leg 2: the swing leg; its foot centre hangs from the hip.
  const double L = p.l - p.R, s = p.a3 - p.R;
  e.q[4] = k.swing_foot.x;
  e.q[5] = k.swing_foot.z;
  e.dq[4] = (p.R + L * std::cos(th[0])) * dth[0] - p.a2 * std::cos(th[1]) * dth[1] -
            s * std::cos(th[2]) * dth[2];
  e.dq[5] = -L * std::sin(th[0]) * dth[0] + p.a2 * std::sin(th[1]) * dth[1] +
            s * std::sin(th[2]) * dth[2];
  return e;
}

double angular_momentum(const KneedBiped& model, const Vec8& q, const Vec8& dq, Vec2 about) {
  const BipedParams& p = model.params();
  double L = 0.0;
  for (int leg = 0; leg < 2; ++leg)
    for (const auto& lm : leg_masses(p)) {
      const Vec2 r = mass_position(lm, q, leg);
      const Eigen::Vector2d v = mass_jacobian(lm, q, leg) * dq;
      // z-component of (r − about) × v in the x–z plane, positive for forward rotation.
      L += lm.m * ((r.z - about.z) * v.x() - (r.x - about.x) * v.y());
    }
  return L;
}

double extended_kinetic_energy(const KneedBiped& model, const Vec8& q, const Vec8& dq) {
  return 0.5 * dq.dot(extended_mass_matrix(model, q) * dq);
}

HeelStrike heel_strike(const KneedBiped& model, const Vec3& th, const Vec3& dth, double x_foot) {
  const BipedParams& p = model.params();
  HeelStrike out;
  out.before = extend(model, th, dth, x_foot);
  const Vec8& q = out.before.q;
  const Mat8 M = extended_mass_matrix(model, q);
  const Mat68 J = impact_jacobian(model, q);
  const Eigen::LDLT<Mat8> Mf(M);
  const Eigen::Matrix<double, 8, 6> MinvJt = Mf.solve(J.transpose());
  const Eigen::Matrix<double, 6, 6> X = J * MinvJt;  // eq. (27)
  const Eigen::Matrix<double, 6, 1> lambda = X.ldlt().solve(J * out.before.dq);  // eq. (26)
  out.after.q = q;
  out.after.dq = out.before.dq - MinvJt * lambda;  // eq. (28)
  // Exchange legs: leg 2 becomes the stance leg, leg 1 the swing leg.
  const Vec8& v = out.after.dq;
  out.th = {q[6], q[3], q[2]};
  out.dth = {v[6], v[3], v[2]};
  out.x_foot = q[4] - p.R * out.th[0];
  return out;
}

}  // namespace kneewalk
