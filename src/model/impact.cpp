#include "model/impact.hpp"

#include <array>
#include <cmath>

namespace kneewalk {

using impact_detail::leg_masses;
using impact_detail::LegMass;
using impact_detail::mass_jacobian;

namespace {

Vec2 mass_position(const LegMass& lm, const Vec8& q, int leg) {
  const int o = 4 * leg;
  return {q[o] + lm.c1 * std::sin(q[o + 2]) + lm.c2 * std::sin(q[o + 3]),
          q[o + 1] + lm.c1 * std::cos(q[o + 2]) + lm.c2 * std::cos(q[o + 3])};
}

}  // namespace

Mat8 extended_mass_matrix(const KneedBiped& model, const Vec8& q) { return extended_mass_matrix_t(model, q); }

Mat68 impact_jacobian(const KneedBiped& model, const Vec8& q) { return impact_jacobian_t(model, q); }

ExtendedState extend(const KneedBiped& model, const Vec3& th, const Vec3& dth, double x_foot) {
  const Kinematics k = kinematics(model, th, x_foot);
  ExtendedState e;
  e.q << k.stance_foot.x, k.stance_foot.z, th[0], th[0], k.swing_foot.x, k.swing_foot.z, th[2], th[1];
  const double a[3] = {th[0], th[1], th[2]}, da[3] = {dth[0], dth[1], dth[2]};
  e.dq = extended_velocity_t(model, a, da);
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
  out.after.q = q;
  out.after.dq = inelastic_impact_t(model, q, out.before.dq);
  // Exchange legs: leg 2 becomes the stance leg, leg 1 the swing leg.
  const Vec8& v = out.after.dq;
  out.th = {q[6], q[3], q[2]};
  out.dth = {v[6], v[3], v[2]};
  out.x_foot = q[4] - p.R * out.th[0];
  return out;
}

}  // namespace kneewalk
