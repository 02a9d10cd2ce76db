#include "model/kneed_biped.hpp"

#include <array>
#include <cmath>

namespace kneewalk {

namespace {

// Each point mass sits at base + Σ_j c_j e(θ_j), base = (x_foot + R θ1, R) being the stance-foot
// centre. This one table is the whole model: M, C, g, energy and kinematics all follow from it.
struct MassPoint {
  double m;
  std::array<double, 3> c;
};

std::array<MassPoint, 4> mass_points(const BipedParams& p) {
  const double L = p.l - p.R;
  return {{{p.m1(), {p.r1() - p.R, 0.0, 0.0}},
           {p.mH, {L, 0.0, 0.0}},
           {p.m2, {L, -p.r2, 0.0}},
           {p.m3, {L, -p.a2, -p.r3}}}};
}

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
inline Vec2 jacobian_column(const BipedParams& p, const MassPoint& mp, const Trig& tr, int j) {
  Vec2 col{mp.c[j] * tr.c[j], -mp.c[j] * tr.s[j]};
  if (j == 0) col.x += p.R;  // rolling of the stance foot
  return col;
}

}  // namespace

KneeReference knee_reference(const ReferenceParams& ref, double t) {
  if (t < ref.delta || t > ref.Tset) return {};
  const double w = M_PI / (ref.Tset - ref.delta);
  const double s = std::sin(w * (t - ref.delta));
  const double c = std::cos(w * (t - ref.delta));
  return {ref.Am * s * s * s, 3.0 * ref.Am * w * s * s * c,
          ref.Am * w * w * (6.0 * s * c * c - 3.0 * s * s * s)};
}

Dynamics dynamics(const BipedParams& p, const Vec3& th, const Vec3& dth) {
  const Trig tr(th);
  Dynamics d;
  d.M.setZero();
  d.h.setZero();
  d.g.setZero();
  d.M(0, 0) = p.I();
  for (const auto& mp : mass_points(p)) {
    std::array<Vec2, 3> J;
    for (int j = 0; j < 3; ++j) J[j] = jacobian_column(p, mp, tr, j);
    // Velocity-product acceleration dJ/dt θ̇ = Σ_j c_j (−sin θ_j, −cos θ_j) θ̇_j².
    Vec2 a;
    for (int j = 0; j < 3; ++j) {
      a.x -= mp.c[j] * tr.s[j] * dth[j] * dth[j];
      a.z -= mp.c[j] * tr.c[j] * dth[j] * dth[j];
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = i; j < 3; ++j) d.M(i, j) += mp.m * (J[i].x * J[j].x + J[i].z * J[j].z);
      d.h[i] += mp.m * (J[i].x * a.x + J[i].z * a.z);
      d.g[i] += p.g * mp.m * J[i].z;  // ∂(m g z)/∂θ_i
    }
  }
  d.M(1, 0) = d.M(0, 1);
  d.M(2, 0) = d.M(0, 2);
  d.M(2, 1) = d.M(1, 2);
  return d;
}

Mat3 coriolis_matrix(const BipedParams& p, const Vec3& th, const Vec3& dth) {
  const Trig tr(th);
  Mat3 C = Mat3::Zero();
  for (const auto& mp : mass_points(p)) {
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

Kinematics kinematics(const BipedParams& p, const Vec3& th, double x_foot) {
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

double clearance(const BipedParams& p, const Vec3& th) {
  return (p.l - p.R) * std::cos(th[0]) - p.a2 * std::cos(th[1]) - (p.a3 - p.R) * std::cos(th[2]);
}

double clearance_rate(const BipedParams& p, const Vec3& th, const Vec3& dth) {
  return -(p.l - p.R) * std::sin(th[0]) * dth[0] + p.a2 * std::sin(th[1]) * dth[1] +
         (p.a3 - p.R) * std::sin(th[2]) * dth[2];
}

double swing_foot_lead(const BipedParams& p, const Vec3& th) {
  return (p.l - p.R) * std::sin(th[0]) - p.a2 * std::sin(th[1]) - (p.a3 - p.R) * std::sin(th[2]);
}

double hip_to_swing_com(const BipedParams& p, const Vec3& th) {
  const Kinematics k = kinematics(p, th);
  const double m = p.m2 + p.m3;
  const double x = (p.m2 * k.thigh_mass.x + p.m3 * k.shank_mass.x) / m;
  const double z = (p.m2 * k.thigh_mass.z + p.m3 * k.shank_mass.z) / m;
  return std::hypot(x - k.hip.x, z - k.hip.z);
}

double kinetic_energy(const BipedParams& p, const Vec3& th, const Vec3& dth) {
  const Dynamics d = dynamics(p, th, Vec3::Zero());
  return 0.5 * dth.dot(d.M * dth);
}

double potential_energy(const BipedParams& p, const Vec3& th) {
  double V = 0.0;
  for (const auto& mp : mass_points(p)) {
    double z = p.R;
    for (int j = 0; j < 3; ++j) z += mp.c[j] * std::cos(th[j]);
    V += mp.m * p.g * z;
  }
  return V;
}

ConstrainedMotion constrained_motion(const BipedParams& p, double th1, double th2, double dth1,
                                     double dth2, const KneeReference& f) {
  const Vec3 th = full_angles(th1, th2, f.f);
  const Vec3 dth{dth1, dth2, dth2 + f.df};
  const Dynamics d = dynamics(p, th, dth);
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

Vec3 knee_impact(const BipedParams& p, const Vec3& th, const Vec3& dth_minus) {
  const Mat3 M = dynamics(p, th, Vec3::Zero()).M;
  const Eigen::RowVector3d J(0.0, 1.0, -1.0);
  const Vec3 MinvJt = M.ldlt().solve(J.transpose());
  const double lambda = -(J * dth_minus)(0) / (J * MinvJt)(0);
  return dth_minus + MinvJt * lambda;
}

WalkerPose pose(const BipedParams& p, const Vec3& th, double x_foot, double t, int step) {
  const Kinematics k = kinematics(p, th, x_foot);
  WalkerPose w;
  w.t = t;
  w.step = step;
  w.legs[0] = {k.hip, k.stance_knee, k.stance_foot, p.R, th[0], true};
  w.legs[1] = {k.hip, k.knee, k.swing_foot, p.R, th[2], false};
  w.masses = {{k.stance_com, p.m1()}, {k.hip, p.mH}, {k.thigh_mass, p.m2}, {k.shank_mass, p.m3}};
  return w;
}

}  // namespace kneewalk
