#include "model/telescopic_biped.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "model/fields.hpp"

namespace kneewalk {

namespace {
Vec2d e(double th) { return {std::sin(th), std::cos(th)}; }
Vec2d de(double th) { return {std::cos(th), -std::sin(th)}; }
Vec2 to2(const Vec2d& v) { return {v.x(), v.y()}; }
}  // namespace

void TelescopicParams::validate() const {
  for (const auto& f : telescopic_fields()) checked(f.name, this->*f.member, f.range);
  if (!(b1 < l))
    throw ParameterError("invalid parameter b1 = " + format_number(b1) + ": must lie below the hip, in (0, l)");
}

void TelescopicReference::validate() const {
  for (const auto& f : telescopic_reference_fields()) checked(f.name, this->*f.member, f.range);
}

LegReference leg_reference(const TelescopicParams& p, const TelescopicReference& ref, double t) {
  if (t >= ref.Tset || t < 0) return {p.b1, 0.0, 0.0};
  const double w = std::numbers::pi / ref.Tset, s = std::sin(w * t), c = std::cos(w * t);
  // d/dt sin³ = 3 w s² c; d²/dt² sin³ = 3 w² (2 s c² − s³).
  return {p.b1 - ref.Am * s * s * s, -ref.Am * 3 * w * s * s * c, -ref.Am * 3 * w * w * (2 * s * c * c - s * s * s)};
}

TelescopicKinematics telescopic_kinematics(const TelescopicParams& p, const Vec2d& th, double b2, double x_foot) {
  const Vec2d f{x_foot, 0.0};
  const Vec2d hip = f + p.l * e(th[0]);
  return {to2(f), to2(f + (p.l - p.b1) * e(th[0])), to2(hip), to2(hip - b2 * e(th[1])),
          to2(hip - (p.l - p.b1 + b2) * e(th[1]))};
}

namespace {
// Per mass: Jacobian columns w.r.t. (θ1, θ2), the velocity part due to ḃ2, and the acceleration
// at θ̈ = 0 (centripetal, Coriolis and b̈2 terms).
struct MassTerms {
  double m;
  Eigen::Matrix2d J;
  Vec2d v_b, bias;
};
std::array<MassTerms, 3> mass_terms(const TelescopicParams& p, const Vec2d& th, const Vec2d& dth,
                                    const LegReference& b) {
  const Vec2d e1 = e(th[0]), d1 = de(th[0]), e2 = e(th[1]), d2 = de(th[1]);
  std::array<MassTerms, 3> t;
  t[0].m = p.mH;
  t[0].J << p.l * d1, Vec2d::Zero();
  t[0].v_b.setZero();
  t[0].bias = -p.l * e1 * dth[0] * dth[0];
  t[1].m = p.m;
  t[1].J << (p.l - p.b1) * d1, Vec2d::Zero();
  t[1].v_b.setZero();
  t[1].bias = -(p.l - p.b1) * e1 * dth[0] * dth[0];
  t[2].m = p.m;
  t[2].J << p.l * d1, -b.b * d2;
  t[2].v_b = -b.db * e2;
  t[2].bias = -p.l * e1 * dth[0] * dth[0] + b.b * e2 * dth[1] * dth[1] - 2 * b.db * d2 * dth[1] - b.ddb * e2;
  return t;
}
}  // namespace

std::array<Vec2, 3> mass_velocities(const TelescopicParams& p, const Vec2d& th, const Vec2d& dth, double b2,
                                    double db2) {
  const auto t = mass_terms(p, th, dth, {b2, db2, 0.0});
  std::array<Vec2, 3> v;
  for (int i = 0; i < 3; ++i) v[i] = to2(t[i].J * dth + t[i].v_b);
  return v;
}

double telescopic_kinetic_energy(const TelescopicParams& p, const Vec2d& th, const Vec2d& dth, const LegReference& b) {
  double K = 0.0;
  for (const MassTerms& t : mass_terms(p, th, dth, b)) K += 0.5 * t.m * (t.J * dth + t.v_b).squaredNorm();
  return K;
}

double telescopic_potential_energy(const TelescopicParams& p, const Vec2d& th, double b2) {
  const TelescopicKinematics k = telescopic_kinematics(p, th, b2);
  return p.g * (p.mH * k.hip.z + p.m * k.stance_mass.z + p.m * k.swing_mass.z);
}

TelescopicMotion telescopic_motion(const TelescopicParams& p, const Vec2d& th, const Vec2d& dth,
                                   const LegReference& b) {
  const auto terms = mass_terms(p, th, dth, b);
  const Vec2d gv{0.0, p.g};
  TelescopicMotion out;
  out.M.setZero();
  Vec2d rhs = Vec2d::Zero();
  for (const MassTerms& t : terms) {
    out.M += t.m * t.J.transpose() * t.J;
    rhs -= t.m * t.J.transpose() * (t.bias + gv);
  }
  out.ddth = out.M.ldlt().solve(rhs);
  // Generalised force along b2: Q_b = m ∂p2/∂b2 · (p̈2 + g ẑ), ∂p2/∂b2 = −e(θ2).
  const MassTerms& s = terms[2];
  const Vec2d a2 = s.J * out.ddth + s.bias;
  out.u = s.m * (-e(th[1])).dot(a2 + gv);
  return out;
}

double telescopic_clearance(const TelescopicParams& p, const Vec2d& th, double b2) {
  return telescopic_kinematics(p, th, b2).swing_foot.z;
}
double telescopic_swing_lead(const TelescopicParams& p, const Vec2d& th, double b2) {
  const TelescopicKinematics k = telescopic_kinematics(p, th, b2);
  return k.swing_foot.x - k.stance_foot.x;
}

namespace {
// Jacobians of (mH, mass a, mass b) w.r.t. q = (x_H, z_H, θa, θb).
std::array<Eigen::Matrix<double, 2, 4>, 3> extended_jacobians(const TelescopicParams& p, const Vec4d& q) {
  std::array<Eigen::Matrix<double, 2, 4>, 3> J;
  for (auto& j : J) {
    j.setZero();
    j.leftCols<2>().setIdentity();
  }
  J[1].col(2) = -p.b1 * de(q[2]);
  J[2].col(3) = -p.b1 * de(q[3]);
  return J;
}
}  // namespace

Mat4d telescopic_extended_mass_matrix(const TelescopicParams& p, const Vec4d& q) {
  const auto J = extended_jacobians(p, q);
  const double m[3] = {p.mH, p.m, p.m};
  Mat4d M = Mat4d::Zero();
  for (int i = 0; i < 3; ++i) M += m[i] * J[i].transpose() * J[i];
  return M;
}

Eigen::Matrix<double, 2, 4> telescopic_impact_jacobian(const TelescopicParams& p, const Vec4d& q) {
  // Foot b = hip − l e(θb) at rest after the strike.
  Eigen::Matrix<double, 2, 4> J = Eigen::Matrix<double, 2, 4>::Zero();
  J.leftCols<2>().setIdentity();
  J.col(3) = -p.l * de(q[3]);
  return J;
}

double telescopic_angular_momentum(const TelescopicParams& p, const Vec4d& q, const Vec4d& dq, Vec2 about) {
  const auto J = extended_jacobians(p, q);
  const Vec2d hip{q[0], q[1]};
  const Vec2d pos[3] = {hip, hip - p.b1 * e(q[2]), hip - p.b1 * e(q[3])};
  const double m[3] = {p.mH, p.m, p.m};
  double L = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Vec2d r = pos[i] - Vec2d{about.x, about.z};
    const Vec2d v = J[i] * dq;
    L += m[i] * (r.x() * v.y() - r.y() * v.x());
  }
  return L;
}

double telescopic_extended_kinetic_energy(const TelescopicParams& p, const Vec4d& q, const Vec4d& dq) {
  return 0.5 * dq.dot(telescopic_extended_mass_matrix(p, q) * dq);
}

TelescopicHeelStrike telescopic_heel_strike(const TelescopicParams& p, const Vec2d& th, const Vec2d& dth,
                                            double x_foot) {
  TelescopicHeelStrike hs;
  const Vec2d hip = Vec2d{x_foot, 0.0} + p.l * e(th[0]);
  const Vec2d vhip = p.l * de(th[0]) * dth[0];
  hs.q << hip, th[0], th[1];
  hs.dq_minus << vhip, dth[0], dth[1];
  const Mat4d M = telescopic_extended_mass_matrix(p, hs.q);
  const Eigen::Matrix<double, 2, 4> J = telescopic_impact_jacobian(p, hs.q);
  const Mat4d Minv = M.inverse();
  const Eigen::Matrix2d X = J * Minv * J.transpose();
  hs.dq_plus = hs.dq_minus - Minv * J.transpose() * X.ldlt().solve(J * hs.dq_minus);
  hs.th = {th[1], th[0]};
  hs.dth = {hs.dq_plus[3], hs.dq_plus[2]};
  hs.x_foot = hip.x() - p.l * std::sin(th[1]);
  return hs;
}

WalkerPose telescopic_pose(const TelescopicParams& p, const Vec2d& th, double b2, double x_foot, double t, int step) {
  const TelescopicKinematics k = telescopic_kinematics(p, th, b2, x_foot);
  WalkerPose w;
  w.t = t;
  w.step = step;
  w.legs[0] = {k.hip, k.stance_mass, k.stance_foot, 0.0, th[0], true};
  w.legs[1] = {k.hip, k.swing_mass, k.swing_foot, 0.0, th[1], false};
  w.masses = {{k.hip, p.mH}, {k.stance_mass, p.m}, {k.swing_mass, p.m}};
  return w;
}

}  // namespace kneewalk
