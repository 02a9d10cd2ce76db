#include "model/kneed_biped.hpp"

#include <array>
#include <cmath>

namespace kneewalk {

namespace {

struct Trig {
  std::array<double, 3> s, c;
  explicit Trig(const Vec3& th) {
    for (int j = 0; j < 3; ++j) {
      s[j] = std::sin(th[j]);
      c[j] = std::cos(th[j]);
    }
  }
};

// Column j of the Jacobian of a mass position: ∂p/∂θ_j.
using MassPoint = KneedBiped::MassPoint;

inline Vec2 jacobian_column(const BipedParams& p, const MassPoint& mp, const Trig& tr, int j) {
  Vec2 col{mp.c[j] * tr.c[j], -mp.c[j] * tr.s[j]};
  if (j == 0) col.x += p.R;  // rolling of the stance foot
  return col;
}

}  // namespace

KneedBiped::KneedBiped(const BipedParams& p) : p_(p) {
  p_.validate();
  const double L = p.l - p.R;
  masses_ = {{{p.m1(), {p.r1() - p.R, 0.0, 0.0}},
              {p.mH, {L, 0.0, 0.0}},
              {p.m2, {L, -p.r2, 0.0}},
              {p.m3, {L, -p.a2, -p.r3}}}};
  I_ = p.I();
}

KneeReference knee_reference(const ReferenceParams& ref, double t) {
  if (t < ref.delta || t > ref.Tset) return {};
  const double w = M_PI / (ref.Tset - ref.delta);
  const double s = std::sin(w * (t - ref.delta));
  const double c = std::cos(w * (t - ref.delta));
  return {ref.Am * s * s * s, 3.0 * ref.Am * w * s * s * c,
          ref.Am * w * w * (6.0 * s * c * c - 3.0 * s * s * s)};
}

Dynamics dynamics(const KneedBiped& model, const Vec3& th, const Vec3& dth) {
  const BipedParams& p = model.params();
  const Trig tr(th);
  // Plain scalars rather than Eigen element access: this is the simulator's inner loop.
  double M[3][3] = {{model.stance_inertia(), 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double h[3] = {0, 0, 0}, g[3] = {0, 0, 0};
  for (const auto& mp : model.mass_points()) {
    double Jx[3], Jz[3];
    double ax = 0.0, az = 0.0;  // velocity-product acceleration Σ_j c_j (−sin θ_j, −cos θ_j) θ̇_j²
    for (int j = 0; j < 3; ++j) {
      Jx[j] = mp.c[j] * tr.c[j];
      Jz[j] = -mp.c[j] * tr.s[j];
      const double w2 = dth[j] * dth[j];
      ax += Jz[j] * w2;
      az -= Jx[j] * w2;
    }
    Jx[0] += p.R;  // rolling of the stance foot
    for (int i = 0; i < 3; ++i) {
      for (int j = i; j < 3; ++j) M[i][j] += mp.m * (Jx[i] * Jx[j] + Jz[i] * Jz[j]);
      h[i] += mp.m * (Jx[i] * ax + Jz[i] * az);
      g[i] += p.g * mp.m * Jz[i];  // ∂(m g z)/∂θ_i
    }
  }
  Dynamics d;
  d.M << M[0][0], M[0][1], M[0][2], M[0][1], M[1][1], M[1][2], M[0][2], M[1][2], M[2][2];
  d.h << h[0], h[1], h[2];
  d.g << g[0], g[1], g[2];
  return d;
}

Mat3 coriolis_matrix(const KneedBiped& model, const Vec3& th, const Vec3& dth) {
  const BipedParams& p = model.params();
  const Trig tr(th);
  Mat3 C = Mat3::Zero();
  for (const auto& mp : model.mass_points()) {
    for (int i = 0; i < 3; ++i) {
      const Vec2 Ji = jacobian_column(p, mp, tr, i);
      for (int j = 0; j < 3; ++j) {
        const Vec2 dJj{-mp.c[j] * tr.s[j] * dth[j], -mp.c[j] * tr.c[j] * dth[j]};
        C(i, j) += mp.m * (Ji.x * dJj.x + Ji.z * dJj.z);
      }
    }
  }
  return C;
}

Kinematics kinematics(const KneedBiped& model, const Vec3& th, double x_foot) {
  const BipedParams& p = model.params();
  auto along = [](Vec2 from, double d, double angle) {
    return Vec2{from.x + d * std::sin(angle), from.z + d * std::cos(angle)};
  };
  Kinematics k;
  k.stance_foot = {x_foot + p.R * th[0], p.R};
  k.stance_com = along(k.stance_foot, p.r1() - p.R, th[0]);
  k.stance_knee = along(k.stance_foot, p.a3 - p.R, th[0]);
  k.hip = along(k.stance_foot, p.l - p.R, th[0]);
  k.thigh_mass = along(k.hip, -p.r2, th[1]);
  k.knee = along(k.hip, -p.a2, th[1]);
  k.shank_mass = along(k.knee, -p.r3, th[2]);
  k.swing_foot = along(k.knee, -(p.a3 - p.R), th[2]);
  return k;
}

double clearance(const KneedBiped& model, const Vec3& th) {
  const BipedParams& p = model.params();
  return (p.l - p.R) * std::cos(th[0]) - p.a2 * std::cos(th[1]) - (p.a3 - p.R) * std::cos(th[2]);
}

double clearance_rate(const KneedBiped& model, const Vec3& th, const Vec3& dth) {
  const BipedParams& p = model.params();
  return -(p.l - p.R) * std::sin(th[0]) * dth[0] + p.a2 * std::sin(th[1]) * dth[1] +
         (p.a3 - p.R) * std::sin(th[2]) * dth[2];
}

double swing_foot_lead(const KneedBiped& model, const Vec3& th) {
  const BipedParams& p = model.params();
  return (p.l - p.R) * std::sin(th[0]) - p.a2 * std::sin(th[1]) - (p.a3 - p.R) * std::sin(th[2]);
}

double hip_to_swing_com(const KneedBiped& model, const Vec3& th) {
  const BipedParams& p = model.params();
  const Kinematics k = kinematics(model, th);
  const double m = p.m2 + p.m3;
  const double x = (p.m2 * k.thigh_mass.x + p.m3 * k.shank_mass.x) / m;
  const double z = (p.m2 * k.thigh_mass.z + p.m3 * k.shank_mass.z) / m;
  return std::hypot(x - k.hip.x, z - k.hip.z);
}

double kinetic_energy(const KneedBiped& model, const Vec3& th, const Vec3& dth) {
  const Dynamics d = dynamics(model, th, Vec3::Zero());
  return 0.5 * dth.dot(d.M * dth);
}

double potential_energy(const KneedBiped& model, const Vec3& th) {
  const BipedParams& p = model.params();
  double V = 0.0;
  for (const auto& mp : model.mass_points()) {
    double z = p.R;
    for (int j = 0; j < 3; ++j) z += mp.c[j] * std::cos(th[j]);
    V += mp.m * p.g * z;
  }
  return V;
}

ConstrainedMotion constrained_motion(const KneedBiped& model, double th1, double th2, double dth1,
                                     double dth2, const KneeReference& f) {
  const Vec3 th = full_angles(th1, th2, f.f);
  const Vec3 dth{dth1, dth2, dth2 + f.df};
  const Dynamics d = dynamics(model, th, dth);
  // Project eq. (1) onto the directions the knee torque cannot act on: θ = T q + e3 f with
  // T = [e1, e2 + e3]; T^T S = 0 removes u_K.
  const double A11 = d.M(0, 0);
  const double A12 = d.M(0, 1) + d.M(0, 2);
  const double A22 = d.M(1, 1) + 2.0 * d.M(1, 2) + d.M(2, 2);
  const double b1 = -(d.M(0, 2) * f.ddf + d.h[0] + d.g[0]);
  const double b2 = -((d.M(1, 2) + d.M(2, 2)) * f.ddf + d.h[1] + d.h[2] + d.g[1] + d.g[2]);
  const double det = A11 * A22 - A12 * A12;
  ConstrainedMotion out;
  out.ddth1 = (A22 * b1 - A12 * b2) / det;
  out.ddth2 = (A11 * b2 - A12 * b1) / det;
  // Third row of eq. (1) with S = [0 −1 1]^T: the torque that enforces the flexion.
  out.u = d.M(2, 0) * out.ddth1 + d.M(2, 1) * out.ddth2 + d.M(2, 2) * (out.ddth2 + f.ddf) + d.h[2] +
          d.g[2];
  return out;
}

Vec3 knee_impact(const KneedBiped& model, const Vec3& th, const Vec3& dth_minus) {
  const Mat3 M = dynamics(model, th, Vec3::Zero()).M;
  const Eigen::RowVector3d J(0.0, 1.0, -1.0);
  const Vec3 MinvJt = M.ldlt().solve(J.transpose());
  const double lambda = -(J * dth_minus)(0) / (J * MinvJt)(0);
  return dth_minus + MinvJt * lambda;
}

WalkerPose pose(const KneedBiped& model, const Vec3& th, double x_foot, double t, int step) {
  const BipedParams& p = model.params();
  const Kinematics k = kinematics(model, th, x_foot);
  WalkerPose w;
  w.t = t;
  w.step = step;
  w.legs[0] = {k.hip, k.stance_knee, k.stance_foot, p.R, th[0], true};
  w.legs[1] = {k.hip, k.knee, k.swing_foot, p.R, th[2], false};
  w.masses = {{k.stance_com, p.m1()}, {k.hip, p.mH}, {k.thigh_mass, p.m2}, {k.shank_mass, p.m3}};
  return w;
}

}  // namespace kneewalk
