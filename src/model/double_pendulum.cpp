#include "model/double_pendulum.hpp"

#include <cmath>
#include <numbers>

namespace kneewalk {

namespace {
Dynamics frozen_stance(const KneedBiped& model, double th2, double dth2, const KneeReference& f) {
  return dynamics(model, full_angles(0.0, th2, f.f), {0.0, dth2, dth2 + f.df});
}
}  // namespace

PendulumMotion pendulum_motion(const KneedBiped& model, double th2, double dth2, const KneeReference& f) {
  const Dynamics d = frozen_stance(model, th2, dth2, f);
  // Rows 2–3 of eq. (1) with θ3 = θ2 + f, projected on the direction the knee torque cannot act on.
  const double A = d.M(1, 1) + 2.0 * d.M(1, 2) + d.M(2, 2);
  const double b = -((d.M(1, 2) + d.M(2, 2)) * f.ddf + d.h[1] + d.h[2] + d.g[1] + d.g[2]);
  PendulumMotion m;
  m.ddth2 = b / A;
  m.u = d.M(2, 1) * m.ddth2 + d.M(2, 2) * (m.ddth2 + f.ddf) + d.h[2] + d.g[2];
  return m;
}

double pendulum_energy(const KneedBiped& model, double th2, double dth2, const KneeReference& f) {
  const BipedParams& p = model.params();
  const Vec3 th = full_angles(0.0, th2, f.f);
  const Vec3 dth{0.0, dth2, dth2 + f.df};
  const Kinematics k = kinematics(model, th);
  const double V = p.g * (p.m2 * (k.thigh_mass.z - k.hip.z) + p.m3 * (k.shank_mass.z - k.hip.z));
  return kinetic_energy(model, th, dth) + V;
}

double pendulum_pivot_to_com(const KneedBiped& model, double th2, const KneeReference& f) {
  return hip_to_swing_com(model, full_angles(0.0, th2, f.f));
}

double swing_half_period(const BipedParams& p) {
  const double I_hip = p.m2 * p.r2 * p.r2 + p.m3 * (p.a2 + p.r3) * (p.a2 + p.r3);
  const double md = p.m2 * p.r2 + p.m3 * (p.a2 + p.r3);
  return std::numbers::pi * std::sqrt(I_hip / (md * p.g));
}

}  // namespace kneewalk
