#pragma once
// The planar kneed biped with semicircular feet (Fig. 1, Appendix A), derived from the
// kinematics of its point masses. Angles are from the vertical; for every segment the unit
// vector from its lower end toward the hip is e(θ) = (sin θ, cos θ). θ1: stance leg,
// θ2: swing thigh, θ3: swing shank. Knee flexion is θ3 − θ2 ≥ 0 (the shank swings back).
#include <array>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <vector>

#include <Eigen/Dense>

#include "model/knee_table.hpp"
#include "model/params.hpp"
#include "model/trig.hpp"
#include "geometry/pose.hpp"

namespace kneewalk {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Knee flexion reference f(t) of eq. (4) and its first two time derivatives. Generic in the
// scalar so that forward-mode automatic differentiation (sim/variational.hpp) can carry
// derivatives with respect to the state, time and (A_m, T_set, δ) through the same code.
template <class S>
struct KneeReferenceT {
  S f = S(0.0), df = S(0.0), ddf = S(0.0);
};
using KneeReference = KneeReferenceT<double>;

// Eq. (4) inside [δ, T_set] from the sine s and cosine c of its phase w (t − δ), w = π/(T_set − δ).
template <class S>
KneeReferenceT<S> knee_reference_from(const S& Am, const S& w, const S& s, const S& c) {
  return {Am * s * s * s, 3.0 * Am * w * s * s * c, Am * w * w * (6.0 * s * c * c - 3.0 * s * s * s)};
}
template <class S>
KneeReferenceT<S> knee_reference_t(const S& Am, const S& Tset, const S& delta, const S& t) {
  using std::cos;
  using std::sin;
  // Outside [δ, T_set] f ≡ 0; f, ḟ, f̈ and their parameter derivatives all vanish at both ends,
  // so the branch is continuous to first order in every argument.
  if (t < delta || t > Tset) return {};
  const S w = std::numbers::pi / (Tset - delta);
  const S phase = w * (t - delta);
  if constexpr (std::is_same_v<S, double>) {
    const SinCos sc = sincos_of(phase);
    return knee_reference_from(Am, w, sc.s, sc.c);
  } else {
    return knee_reference_from(Am, w, S(sin(phase)), S(cos(phase)));
  }
}
// The rich flexion family: a Bézier curve of degree N = m + 3 on s = t/T_set ∈ [0, 1]
// whose ordinates are 0, 0, c_1..c_m, 0, 0, so that f = ḟ = 0 at both ends (the step starts with
// the knee locked and the lock at T_set stays lossless); m = shape.size() ≤ kMaxShape. Generic in
// the scalar like eq. (4), with the ordinates constant; f̈ may jump at 0 and T_set.
constexpr std::size_t kMaxShape = 12;
template <class S>
KneeReferenceT<S> bezier_reference_t(const std::vector<double>& shape, const S& Tset, const S& t) {
  if (t < 0.0 || t > Tset) return {};
  const int N = static_cast<int>(shape.size()) + 3;
  double c[kMaxShape + 4] = {};
  for (std::size_t k = 0; k < shape.size(); ++k) c[k + 2] = shape[k];
  const S s = t / Tset, r = 1.0 - s;
  // de Casteljau on the ordinates and on their first and second differences.
  auto curve = [&](int order) {
    const int n = N - order;
    S b[kMaxShape + 4]{};
    for (int k = 0; k <= n; ++k) {
      const double d = order == 0 ? c[k] : order == 1 ? c[k + 1] - c[k] : c[k + 2] - 2.0 * c[k + 1] + c[k];
      b[k] = S(d);
    }
    for (int level = n; level > 0; --level)
      for (int k = 0; k < level; ++k) b[k] = r * b[k] + s * b[k + 1];
    return b[0];
  };
  const double n1 = N, n2 = N * (N - 1.0);
  return {curve(0), curve(1) * (n1 / Tset), curve(2) * (n2 / (Tset * Tset))};
}

// One's own sampled flexion (model/knee_table.hpp) on s = t/T_set, generic in the scalar like
// eq. (4): the interval is chosen on the value of s, the cubic carries the derivatives.
template <class S>
KneeReferenceT<S> table_reference_t(const KneeTable& table, const S& Tset, const S& t) {
  if (t < 0.0 || t > Tset) return {};
  const S s = t / Tset;
  double s_value;
  if constexpr (std::is_arithmetic_v<S>) {
    s_value = s;
  } else {
    s_value = s.value();
  }
  S f, fs, fss;
  table.at(table.interval(s_value), s, f, fs, fss);
  return {f, fs / Tset, fss / (Tset * Tset)};
}

// The reference of `ref`'s family at t: eq. (4) in (A_m, T_set, δ), the Bézier flexion when
// ref.shape is set or the sampled one when ref.table is (A_m and δ then unused). The parameters
// come apart so that a caller can seed their derivatives.
template <class S>
KneeReferenceT<S> knee_reference_t(const ReferenceParams& ref, const S& Am, const S& Tset, const S& delta, const S& t) {
  if (ref.table) return table_reference_t(*ref.table, Tset, t);
  if (!ref.shape.empty()) return bezier_reference_t(ref.shape, Tset, t);
  return knee_reference_t(Am, Tset, delta, t);
}
// The reference of `ref`'s family at t.
KneeReference knee_reference(const ReferenceParams& ref, double t);
// The same at two times, eq. (4)'s two phases in one sincos2 call (each result is
// knee_reference's at its time to the bit: the lanes are independent).
inline std::array<KneeReference, 2> knee_reference_pair(const ReferenceParams& ref, double ta, double tb) {
  if (!ref.shape.empty() || ref.table) return {knee_reference(ref, ta), knee_reference(ref, tb)};
  const double w = std::numbers::pi / (ref.Tset - ref.delta);
  const bool outside[2] = {ta < ref.delta || ta > ref.Tset, tb < ref.delta || tb > ref.Tset};
  const SinCos2 sc = sincos2(outside[0] ? 0.0 : w * (ta - ref.delta), outside[1] ? 0.0 : w * (tb - ref.delta));
  std::array<KneeReference, 2> out{};
  for (int i = 0; i < 2; ++i)
    if (!outside[i]) out[i] = knee_reference_from(ref.Am, w, sc.s[i], sc.c[i]);
  return out;
}

// The model: parameters plus the constants derived from them once (the point-mass table).
// Immutable after construction; every function below is pure in it.
class KneedBiped {
 public:
  // Each point mass sits at base + Σ_j c_j e(θ_j), base = (x_foot + R θ1, R) being the
  // stance-foot centre. This table is the whole model: M, C, g, energy and kinematics follow.
  struct MassPoint {
    double m;
    std::array<double, 3> c;
  };

  explicit KneedBiped(const BipedParams& p);  // validates; throws ParameterError
  const BipedParams& params() const { return p_; }
  const std::array<MassPoint, 4>& mass_points() const { return masses_; }
  double stance_inertia() const { return I_; }

  // Sums over the mass points, from which M, h and g follow in closed form (dynamics_closed_t):
  // K_ij = Σ m c_i c_j, k_j = Σ m c_j, m = Σ m.
  struct MassSums {
    double K[3][3];
    double k[3];
    double m;
  };
  const MassSums& mass_sums() const { return sums_; }

 private:
  BipedParams p_;
  std::array<MassPoint, 4> masses_;
  double I_;
  MassSums sums_;
};

// M(θ), h = C(θ, θ̇) θ̇ and g(θ) of eq. (1) in plain arrays, generic in the scalar (see
// knee_reference_t); dynamics() below is its double instance in Eigen form.
template <class S>
struct DynamicsT {
  S M[3][3];  // symmetric
  S h[3], g[3];
};
template <class S>
DynamicsT<S> dynamics_t(const KneedBiped& model, const S th[3], const S dth[3]) {
  using std::cos;
  using std::sin;
  const BipedParams& p = model.params();
  S sn[3], cs[3];
  for (int j = 0; j < 3; ++j) {
    sn[j] = sin(th[j]);
    cs[j] = cos(th[j]);
  }
  DynamicsT<S> d;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) d.M[i][j] = S(0.0);
    d.h[i] = d.g[i] = S(0.0);
  }
  d.M[0][0] = S(model.stance_inertia());
  for (const auto& mp : model.mass_points()) {
    S Jx[3], Jz[3];
    S ax(0.0), az(0.0);  // velocity-product acceleration Σ_j c_j (−sin θ_j, −cos θ_j) θ̇_j²
    for (int j = 0; j < 3; ++j) {
      Jx[j] = mp.c[j] * cs[j];
      Jz[j] = -mp.c[j] * sn[j];
      const S w2 = dth[j] * dth[j];
      ax += Jz[j] * w2;
      az -= Jx[j] * w2;
    }
    Jx[0] += p.R;  // rolling of the stance foot
    for (int i = 0; i < 3; ++i) {
      for (int j = i; j < 3; ++j) d.M[i][j] += mp.m * (Jx[i] * Jx[j] + Jz[i] * Jz[j]);
      d.h[i] += mp.m * (Jx[i] * ax + Jz[i] * az);
      // ∂(m g z)/∂θ_i; on a slope ∂(m g (z cos γ − x sin γ))/∂θ_i.
      if (p.slope == 0.0)
        d.g[i] += p.g * mp.m * Jz[i];
      else
        d.g[i] += p.g * mp.m * (std::cos(p.slope) * Jz[i] - std::sin(p.slope) * Jx[i]);
    }
  }
  d.M[1][0] = d.M[0][1];
  d.M[2][0] = d.M[0][2];
  d.M[2][1] = d.M[1][2];
  return d;
}

// The same M, h, g in closed form, the simulator's inner loop. With e(θ) = (sin θ, cos θ) and the
// rolling term R in ∂x/∂θ1, the point-mass sums reduce to
//   M_00 = I + K_00 + 2R k_0 cos θ1 + R² m,  M_0j = K_0j cos(θ1 − θ_j) + R k_j cos θ_j,
//   M_ij = K_ij cos(θ_i − θ_j) (i, j ≥ 1),
//   h_i = Σ_j K_ij sin(θ_i − θ_j) θ̇_j² − [i = 0] R Σ_j k_j sin θ_j θ̇_j²,  g_i = −g k_i sin θ_i,
// with the differences from one sine and cosine per angle. On a slope γ the gravity terms are
//   g_i = −g k_i sin(θ_i + γ) − [i = 0] g R m sin γ  (the potential m g (z cos γ − x sin γ)).
//
// The sines and cosines of the angles, taken once per state: the dynamics and the witnesses share
// them. With the knee locked (θ3 = θ2 to the bit) the swing shank's are the thigh's.
template <class S>
struct AngleTrigT {
  S sn[3], cs[3];
  AngleTrigT() = default;
  explicit AngleTrigT(const S th[3]) {
    if constexpr (std::is_same_v<S, double>) {
      const SinCos2 legs = sincos2(th[0], th[1]);
      for (int j = 0; j < 2; ++j) {
        sn[j] = legs.s[j];
        cs[j] = legs.c[j];
      }
      if (th[2] == th[1] && std::signbit(th[2]) == std::signbit(th[1])) {
        sn[2] = sn[1];
        cs[2] = cs[1];
      } else {
        const SinCos shank = sincos_of(th[2]);
        sn[2] = shank.s;
        cs[2] = shank.c;
      }
    } else {
      using std::cos;
      using std::sin;
      for (int j = 0; j < 3; ++j) {
        sn[j] = sin(th[j]);
        cs[j] = cos(th[j]);
      }
    }
  }
};
using AngleTrig = AngleTrigT<double>;

// The trig of angles th from that of nearby angles `from` (at_from = AngleTrig(from)) by the
// angle-addition formulas over d = th − from: sin(a + d) = sin a + (sin a (cos d − 1) + cos a sin d),
// cos(a + d) = cos a + (cos a (cos d − 1) − sin a sin d), with sin d and cos d − 1 from
// sin_cosm1_small. Within 2^-52 absolute of the exact values of th (tests/model/trig_test.cpp).
// False, and `out` untouched, where some |d| exceeds kSmallAngle or is not a number.
inline bool trig_near(const double from[3], const AngleTrig& at_from, const double th[3], AngleTrig& out) {
  const double d[3] = {th[0] - from[0], th[1] - from[1], th[2] - from[2]};
  if (!(std::abs(d[0]) <= kSmallAngle && std::abs(d[1]) <= kSmallAngle && std::abs(d[2]) <= kSmallAngle)) return false;
  const SinCosm1 legs = sin_cosm1_small(Double2{d[0], d[1]}), shank = sin_cosm1_small(Double2{d[2], d[2]});
  const double sd[3] = {legs.s[0], legs.s[1], shank.s[0]}, cm1[3] = {legs.cm1[0], legs.cm1[1], shank.cm1[0]};
  for (int j = 0; j < 3; ++j) {
    const double s = at_from.sn[j], c = at_from.cs[j];
    out.sn[j] = s + (s * cm1[j] + c * sd[j]);
    out.cs[j] = c + (c * cm1[j] - s * sd[j]);
  }
  return true;
}

template <class S>
DynamicsT<S> dynamics_closed_t(const KneedBiped& model, const AngleTrigT<S>& tr, const S dth[3]) {
  const KneedBiped::MassSums& q = model.mass_sums();
  const double R = model.params().R, grav = model.params().g;
  const S* sn = tr.sn;
  const S* cs = tr.cs;
  S w[3];
  for (int j = 0; j < 3; ++j) w[j] = dth[j] * dth[j];
  DynamicsT<S> d;
  for (int i = 0; i < 3; ++i) d.h[i] = S(0.0);
  for (int i = 0; i < 3; ++i) {
    d.M[i][i] = S(q.K[i][i]);
    for (int j = i + 1; j < 3; ++j) {
      const S cij = cs[i] * cs[j] + sn[i] * sn[j];  // cos(θ_i − θ_j)
      const S sij = sn[i] * cs[j] - cs[i] * sn[j];  // sin(θ_i − θ_j)
      d.M[i][j] = d.M[j][i] = q.K[i][j] * cij;
      d.h[i] += q.K[i][j] * sij * w[j];
      d.h[j] -= q.K[i][j] * sij * w[i];
    }
    d.g[i] = -grav * q.k[i] * sn[i];
  }
  if (model.params().slope != 0.0) {
    const double cg = std::cos(model.params().slope), sg = std::sin(model.params().slope);
    for (int i = 0; i < 3; ++i) d.g[i] = -grav * q.k[i] * (sn[i] * cg + cs[i] * sg);
    d.g[0] -= grav * R * q.m * sg;
  }
  d.M[0][0] += model.stance_inertia() + 2.0 * R * q.k[0] * cs[0] + R * R * q.m;
  for (int j = 1; j < 3; ++j) d.M[0][j] = d.M[j][0] = d.M[0][j] + R * q.k[j] * cs[j];
  d.h[0] -= R * (q.k[0] * sn[0] * w[0] + q.k[1] * sn[1] * w[1] + q.k[2] * sn[2] * w[2]);
  return d;
}
template <class S>
DynamicsT<S> dynamics_closed_t(const KneedBiped& model, const S th[3], const S dth[3]) {
  return dynamics_closed_t(model, AngleTrigT<S>(th), dth);
}

// M(θ), the velocity-product vector h = C(θ, θ̇) θ̇, and the gravity vector g(θ) of eq. (1).
struct Dynamics {
  Mat3 M;
  Vec3 h;
  Vec3 g;
};
Dynamics dynamics(const KneedBiped& model, const Vec3& th, const Vec3& dth);

// The Coriolis/centrifugal matrix itself, C = Σ m J^T dJ/dt (so dM/dt − 2C is skew).
Mat3 coriolis_matrix(const KneedBiped& model, const Vec3& th, const Vec3& dth);

// Where everything is. x_foot is the stance-foot centre's x when θ1 = 0 (it rolls: x = x_foot + R θ1).
struct Kinematics {
  Vec2 stance_foot;  // centre of the stance foot
  Vec2 stance_com;   // m1
  Vec2 stance_knee;
  Vec2 hip;         // mH
  Vec2 thigh_mass;  // m2
  Vec2 knee;        // swing knee
  Vec2 shank_mass;  // m3
  Vec2 swing_foot;  // centre of the swing foot
};
Kinematics kinematics(const KneedBiped& model, const Vec3& th, double x_foot = 0.0);

// Height of the lowest point of the swing foot's arc above the stance foot's ground level.
template <class S>
S clearance_t(const KneedBiped& model, const S th[3]) {
  using std::cos;
  const BipedParams& p = model.params();
  return (p.l - p.R) * cos(th[0]) - p.a2 * cos(th[1]) - (p.a3 - p.R) * cos(th[2]);
}
double clearance(const KneedBiped& model, const Vec3& th);
inline double clearance(const KneedBiped& model, const AngleTrig& tr) {
  const BipedParams& p = model.params();
  return (p.l - p.R) * tr.cs[0] - p.a2 * tr.cs[1] - (p.a3 - p.R) * tr.cs[2];
}
// Rate of change of clearance.
template <class S>
S clearance_rate_t(const KneedBiped& model, const S th[3], const S dth[3]) {
  using std::sin;
  const BipedParams& p = model.params();
  return -(p.l - p.R) * sin(th[0]) * dth[0] + p.a2 * sin(th[1]) * dth[1] + (p.a3 - p.R) * sin(th[2]) * dth[2];
}
double clearance_rate(const KneedBiped& model, const Vec3& th, const Vec3& dth);
inline double clearance_rate(const KneedBiped& model, const AngleTrig& tr, const double dth[3]) {
  const BipedParams& p = model.params();
  return -(p.l - p.R) * tr.sn[0] * dth[0] + p.a2 * tr.sn[1] * dth[1] + (p.a3 - p.R) * tr.sn[2] * dth[2];
}
// Horizontal offset of the swing-foot centre ahead of the stance-foot centre.
template <class S>
S swing_foot_lead_t(const KneedBiped& model, const S th[3]) {
  using std::sin;
  const BipedParams& p = model.params();
  return (p.l - p.R) * sin(th[0]) - p.a2 * sin(th[1]) - (p.a3 - p.R) * sin(th[2]);
}
double swing_foot_lead(const KneedBiped& model, const Vec3& th);
inline double swing_foot_lead(const KneedBiped& model, const AngleTrig& tr) {
  const BipedParams& p = model.params();
  return (p.l - p.R) * tr.sn[0] - p.a2 * tr.sn[1] - (p.a3 - p.R) * tr.sn[2];
}
// Distance between the hip and the centre of mass of the swing leg (Fig. 10(f)).
double hip_to_swing_com(const KneedBiped& model, const Vec3& th);

double kinetic_energy(const KneedBiped& model, const Vec3& th, const Vec3& dth);
double potential_energy(const KneedBiped& model, const Vec3& th);
inline double total_energy(const KneedBiped& model, const Vec3& th, const Vec3& dth) {
  return kinetic_energy(model, th, dth) + potential_energy(model, th);
}

// The knee is actuated so that θ3 − θ2 = f(t) exactly (eqs. 5–13): the swing leg keeps two
// degrees of freedom q = (θ1, θ2). Returns the accelerations and the knee torque u_K of eq. (10).
template <class S>
struct ConstrainedMotionT {
  S ddth1 = S(0.0), ddth2 = S(0.0);
  S u = S(0.0);
};
using ConstrainedMotion = ConstrainedMotionT<double>;

// The same from the angles' trig (AngleTrigT of θ1, θ2, θ2 + f) and the velocities θ̇1, θ̇2.
template <class S>
ConstrainedMotionT<S> constrained_motion_t(const KneedBiped& model, const AngleTrigT<S>& tr, const S& dth1,
                                           const S& dth2, const KneeReferenceT<S>& f) {
  const S dth[3] = {dth1, dth2, dth2 + f.df};
  const DynamicsT<S> d = dynamics_closed_t(model, tr, dth);
  // Project eq. (1) onto the directions the knee torque cannot act on: θ = T q + e3 f with
  // T = [e1, e2 + e3]; T^T S = 0 removes u_K. The 2 × 2 system is solved in closed form.
  const S A11 = d.M[0][0];
  const S A12 = d.M[0][1] + d.M[0][2];
  const S A22 = d.M[1][1] + 2.0 * d.M[1][2] + d.M[2][2];
  const S b1 = -(d.M[0][2] * f.ddf + d.h[0] + d.g[0]);
  const S b2 = -((d.M[1][2] + d.M[2][2]) * f.ddf + d.h[1] + d.h[2] + d.g[1] + d.g[2]);
  const S det = A11 * A22 - A12 * A12;
  ConstrainedMotionT<S> out;
  out.ddth1 = (A22 * b1 - A12 * b2) / det;
  out.ddth2 = (A11 * b2 - A12 * b1) / det;
  // Third row of eq. (1) with S = [0 −1 1]^T: the torque that enforces the flexion.
  out.u = d.M[2][0] * out.ddth1 + d.M[2][1] * out.ddth2 + d.M[2][2] * (out.ddth2 + f.ddf) + d.h[2] + d.g[2];
  return out;
}
template <class S>
ConstrainedMotionT<S> constrained_motion_t(const KneedBiped& model, const S& th1, const S& th2, const S& dth1,
                                           const S& dth2, const KneeReferenceT<S>& f) {
  const S th[3] = {th1, th2, th2 + f.f};
  return constrained_motion_t(model, AngleTrigT<S>(th), dth1, dth2, f);
}
ConstrainedMotion constrained_motion(const KneedBiped& model, double th1, double th2, double dth1, double dth2,
                                     const KneeReference& f);

// Full joint state from the reduced one: θ3 = θ2 + f, θ̇3 = θ̇2 + ḟ.
inline Vec3 full_angles(double th1, double th2, double f) { return {th1, th2, th2 + f}; }

// Knee-lock impact (Appendix B.1, eq. 18): completely inelastic, θ̇2 = θ̇3 afterwards.
Vec3 knee_impact(const KneedBiped& model, const Vec3& th, const Vec3& dth_minus);

// Geometric snapshot for renderers.
WalkerPose pose(const KneedBiped& model, const Vec3& th, double x_foot, double t, int step);

}  // namespace kneewalk
