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
  masses_ = {
      {{p.m1(), {p.r1() - p.R, 0.0, 0.0}}, {p.mH, {L, 0.0, 0.0}}, {p.m2, {L, -p.r2, 0.0}}, {p.m3, {L, -p.a2, -p.r3}}}};
  I_ = p.I();
  sums_ = {};
  for (const MassPoint& mp : masses_) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) sums_.K[i][j] += mp.m * mp.c[i] * mp.c[j];
      sums_.k[i] += mp.m * mp.c[i];
    }
    sums_.m += mp.m;
  }
}

KneeReference knee_reference(const ReferenceParams& ref, double t) {
  return knee_reference_t(ref, ref.Am, ref.Tset, ref.delta, t);
}

Dynamics dynamics(const KneedBiped& model, const Vec3& th, const Vec3& dth) {
  const double a[3] = {th[0], th[1], th[2]}, da[3] = {dth[0], dth[1], dth[2]};
  const DynamicsT<double> t = dynamics_t(model, a, da);
  Dynamics d;
  d.M << t.M[0][0], t.M[0][1], t.M[0][2], t.M[1][0], t.M[1][1], t.M[1][2], t.M[2][0], t.M[2][1], t.M[2][2];
  d.h << t.h[0], t.h[1], t.h[2];
  d.g << t.g[0], t.g[1], t.g[2];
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

// Through AngleTrig, as the simulator's witnesses, so that each agrees with them to the bit.
double clearance(const KneedBiped& model, const Vec3& th) {
  const double a[3] = {th[0], th[1], th[2]};
  return clearance(model, AngleTrig(a));
}

double clearance_rate(const KneedBiped& model, const Vec3& th, const Vec3& dth) {
  const double a[3] = {th[0], th[1], th[2]}, da[3] = {dth[0], dth[1], dth[2]};
  return clearance_rate(model, AngleTrig(a), da);
}

double swing_foot_lead(const KneedBiped& model, const Vec3& th) {
  const double a[3] = {th[0], th[1], th[2]};
  return swing_foot_lead(model, AngleTrig(a));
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
    if (p.slope == 0.0) {
      V += mp.m * p.g * z;
      continue;
    }
    // On a slope, from the stance foot's rolling reference x_foot (the walk's x is measured along it).
    double x = p.R * th[0];
    for (int j = 0; j < 3; ++j) x += mp.c[j] * std::sin(th[j]);
    V += mp.m * p.g * (z * std::cos(p.slope) - x * std::sin(p.slope));
  }
  return V;
}

ConstrainedMotion constrained_motion(const KneedBiped& model, double th1, double th2, double dth1, double dth2,
                                     const KneeReference& f) {
  return constrained_motion_t(model, th1, th2, dth1, dth2, f);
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
