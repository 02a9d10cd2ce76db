#pragma once
// Heel strike (Appendix B.2): both legs as separate bodies in extended coordinates
// q = [x1 z1 θ11 θ12 | x2 z2 θ21 θ22] ((x_i, z_i): centre of foot i, θ_i1 shank, θ_i2 thigh,
// half of the hip mass on each leg). Leg 1 leaves the ground, leg 2 strikes it. Six constraints
// hold after the impact: foot 2 on the ground and rolling, hips joined (2), both knees locked.
#include <Eigen/Dense>

#include "model/kneed_biped.hpp"

namespace kneewalk {

using Vec8 = Eigen::Matrix<double, 8, 1>;
using Mat8 = Eigen::Matrix<double, 8, 8>;
using Mat68 = Eigen::Matrix<double, 6, 8>;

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
