#pragma once
// Heel strike (Appendix B.2): both legs as separate bodies in extended coordinates
// q = [x1 z1 θ11 θ12 | x2 z2 θ21 θ22] ((x_i, z_i): centre of foot i, θ_i1 shank, θ_i2 thigh,
// half of the hip mass on each leg). Leg 1 leaves the ground, leg 2 strikes it. Six constraints
// hold after the impact: foot 2 on the ground and rolling, hips joined (2), both knees locked.
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "model/kneed_biped.hpp"

namespace kneewalk {

template <class S>
using Vec8T = Eigen::Matrix<S, 8, 1>;
template <class S>
using Mat8T = Eigen::Matrix<S, 8, 8>;
template <class S>
using Mat68T = Eigen::Matrix<S, 6, 8>;
using Vec8 = Vec8T<double>;
using Mat8 = Mat8T<double>;
using Mat68 = Mat68T<double>;

namespace impact_detail {
// A leg's point masses relative to its foot centre: position = (x, z) + c1 e(θ_shank) + c2 e(θ_thigh).
struct LegMass {
  double m, c1, c2;
};
inline std::array<LegMass, 3> leg_masses(const BipedParams& p) {
  return {{{p.m3, p.a3 - p.r3 - p.R, 0.0}, {p.m2, p.a3 - p.R, p.a2 - p.r2}, {p.mH / 2.0, p.a3 - p.R, p.a2}}};
}

// Jacobian of one mass of leg `leg` (0 or 1) with respect to the 8 extended coordinates.
template <class S>
Eigen::Matrix<S, 2, 8> mass_jacobian(const LegMass& lm, const Vec8T<S>& q, int leg) {
  using std::cos;
  using std::sin;
  Eigen::Matrix<S, 2, 8> J;
  J.setZero();
  const int o = 4 * leg;
  J(0, o) = S(1.0);
  J(1, o + 1) = S(1.0);
  J(0, o + 2) = lm.c1 * cos(q[o + 2]);
  J(1, o + 2) = -lm.c1 * sin(q[o + 2]);
  J(0, o + 3) = lm.c2 * cos(q[o + 3]);
  J(1, o + 3) = -lm.c2 * sin(q[o + 3]);
  return J;
}
}  // namespace impact_detail

// Extended inertia matrix M̄(q) (eq. 21) and constraint Jacobian J_I(q) (eqs. 22–25); generic in
// the scalar so that the heel strike can be differentiated exactly (sim/variational.hpp).
template <class S>
Mat8T<S> extended_mass_matrix_t(const KneedBiped& model, const Vec8T<S>& q) {
  Mat8T<S> M;
  M.setZero();
  for (int leg = 0; leg < 2; ++leg)
    for (const auto& lm : impact_detail::leg_masses(model.params())) {
      const auto J = impact_detail::mass_jacobian<S>(lm, q, leg);
      M.noalias() += lm.m * J.transpose() * J;
    }
  return M;
}

template <class S>
Mat68T<S> impact_jacobian_t(const KneedBiped& model, const Vec8T<S>& q) {
  using std::cos;
  using std::sin;
  const BipedParams& p = model.params();
  const double s = p.a3 - p.R;
  Mat68T<S> J;
  J.setZero();
  // Foot 2 stays on the ground (z2 = R) and rolls (ẋ2 = R θ̇21), eq. (24).
  J(0, 5) = S(1.0);
  J(1, 4) = S(1.0);
  J(1, 6) = S(-p.R);
  // Hips joined, eq. (23) differentiated: hip from leg 1 minus hip from leg 2.
  for (int leg = 0; leg < 2; ++leg) {
    const double sign = leg == 0 ? 1.0 : -1.0;
    const int o = 4 * leg;
    J(2, o) = S(sign);
    J(2, o + 2) = sign * s * cos(q[o + 2]);
    J(2, o + 3) = sign * p.a2 * cos(q[o + 3]);
    J(3, o + 1) = S(sign);
    J(3, o + 2) = -sign * s * sin(q[o + 2]);
    J(3, o + 3) = -sign * p.a2 * sin(q[o + 3]);
  }
  // Knees locked, eq. (25).
  J(4, 2) = S(1.0);
  J(4, 3) = S(-1.0);
  J(5, 6) = S(1.0);
  J(5, 7) = S(-1.0);
  return J;
}

// Extended velocity just before the strike from the joint state (positions enter only through
// the angles).
template <class S>
Vec8T<S> extended_velocity_t(const KneedBiped& model, const S th[3], const S dth[3]) {
  using std::cos;
  using std::sin;
  const BipedParams& p = model.params();
  const double L = p.l - p.R, s = p.a3 - p.R;
  Vec8T<S> dq;
  // Leg 1: the stance leg, rigid, its foot rolling; leg 2: the swing leg, its foot centre
  // hanging from the hip.
  dq << p.R * dth[0], S(0.0), dth[0], dth[0],
      (p.R + L * cos(th[0])) * dth[0] - p.a2 * cos(th[1]) * dth[1] - s * cos(th[2]) * dth[2],
      -L * sin(th[0]) * dth[0] + p.a2 * sin(th[1]) * dth[1] + s * sin(th[2]) * dth[2], dth[2], dth[1];
  return dq;
}

// Completely inelastic impact, eqs. (26)–(28): the extended velocity after the strike.
template <class S>
Vec8T<S> inelastic_impact_t(const KneedBiped& model, const Vec8T<S>& q, const Vec8T<S>& dq) {
  const Mat8T<S> M = extended_mass_matrix_t(model, q);
  const Mat68T<S> J = impact_jacobian_t(model, q);
  const Eigen::LDLT<Mat8T<S>> Mf(M);
  const Eigen::Matrix<S, 8, 6> MinvJt = Mf.solve(J.transpose());
  const Eigen::Matrix<S, 6, 6> X = J * MinvJt;                   // eq. (27)
  const Eigen::Matrix<S, 6, 1> lambda = X.ldlt().solve(J * dq);  // eq. (26)
  return dq - MinvJt * lambda;                                   // eq. (28)
}

// Extended inertia matrix M̄(q) (eq. 21) and constraint Jacobian J_I(q) (eqs. 22–25).
Mat8 extended_mass_matrix(const KneedBiped& model, const Vec8& q);
Mat68 impact_jacobian(const KneedBiped& model, const Vec8& q);

// Extended position and velocity of the robot just before the strike, from the joint state.
struct ExtendedState {
  Vec8 q, dq;
};
ExtendedState extend(const KneedBiped& model, const Vec3& th, const Vec3& dth, double x_foot);

// Angular momentum of the whole robot about a point on the ground, in extended coordinates.
double angular_momentum(const KneedBiped& model, const Vec8& q, const Vec8& dq, Vec2 about);
double extended_kinetic_energy(const KneedBiped& model, const Vec8& q, const Vec8& dq);

struct HeelStrike {
  Vec3 th, dth;       // joint state after the strike, legs exchanged
  double x_foot = 0;  // new stance foot's rolling reference (its centre is at x_foot + R θ1)
  ExtendedState before, after;
};
// Completely inelastic impact, eq. (28), then relabelling of the legs.
HeelStrike heel_strike(const KneedBiped& model, const Vec3& th, const Vec3& dth, double x_foot);

}  // namespace kneewalk
