#pragma once
// Exact first derivatives of one step of the kneed walker (the variational equations of the
// reduced flow, carried through the knee lock and the heel strike), by forward-mode automatic
// differentiation of the model's own scalar-generic code (model/kneed_biped.hpp, impact.hpp).
//
// A step is differentiated along `columns`: the section state s = (θ1, θ̇1, θ̇2) and optionally
// the reference parameters p = (A_m, T_set, δ). The reduced state x = (θ1, θ2, θ̇1, θ̇2, W)
// (W: the knee work) carries its sensitivity Φ = ∂x/∂(columns), with Φ(0) = ∂x0/∂s
// (θ2 = −θ1 on the section) and Φ̇ = F_x Φ + F_p ∂p/∂(columns).
//
// Discontinuities:
// - the kinks of f at δ and T_set are time events whose times depend on p, but f, ḟ, f̈ are
//   continuous there (sin³), so F⁻ = F⁺ and the saltation (F⁻ − F⁺) ∂τ/∂p vanishes: Φ is
//   continuous; only its rate jumps, which the break points keep inside no stepper step. A
//   Bézier or sampled flexion arrives at T_set with f̈ ≠ 0: there the saltation is applied;
// - the knee lock at T_set maps θ̇ ↦ (I − M⁻¹Jᵀ(JM⁻¹Jᵀ)⁻¹J) θ̇ with J = [0 1 −1]; on velocities
//   θ̇ = T q̇ + e3 ḟ (T = [e1, e2 + e3], JT = 0) it is q̇ ↦ q̇ + (first rows of) P e3 ḟ, and
//   ḟ(T_set) = 0 for every parameter value: its Jacobian is the identity in every column;
// - a state event w(x, t, p) = 0 at τ moves with the columns by dτ = −(w_x Φ + w_p ∂p)/ẇ, and a
//   quantity q evaluated there by dq = q_x Φ + q_p ∂p + q̇ dτ; the heel strike Δ maps the
//   pre-impact sensitivity Φ + F⁻ dτ by its Jacobian Δ_x (plus Δ_t dτ + Δ_p ∂p, which vanish
//   after T_set). Its saltation matrix S = Δ_x + (F⁺ − Δ_x F⁻ − Δ_t) w_x / ẇ is reported too.
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "model/impact.hpp"
#include "model/kneed_biped.hpp"

namespace kneewalk::sim {

inline constexpr int kSectionColumns = 3;  // (θ1, θ̇1, θ̇2)
inline constexpr int kParamColumns = 3;    // (A_m, T_set, δ)

template <int N>
using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

// Derivatives of one walked step along its columns (3, or 6 with the parameters).
struct StepSensitivity {
  int columns = kSectionColumns;
  Eigen::Matrix<double, 3, Eigen::Dynamic> next;  // ∂P/∂(columns): P the Poincaré map on s
  Eigen::RowVectorXd duration;                    // ∂T
  Eigen::RowVectorXd hip_advance;                 // ∂(step length)
  Eigen::RowVectorXd knee_work;                   // ∂W (zero unless the work is measured)
  Eigen::RowVectorXd midswing_clearance;          // ∂(clearance where the feet pass), if passed
  Eigen::RowVectorXd min_clearance;               // ∂(lowest mid-swing dip), if there is one
  // On the reduced state (θ1, θ2, θ̇1, θ̇2) just before / just after the heel strike.
  Eigen::Matrix4d impact_jacobian = Eigen::Matrix4d::Zero();  // Δ_x
  Eigen::Matrix4d saltation = Eigen::Matrix4d::Zero();        // S
};

// The point-gradient variables of an event: (θ1, θ2, θ̇1, θ̇2, t, A_m, T_set, δ).
inline constexpr int kGradVars = 8;
using Grad = Ad<kGradVars>;

// A scalar variable with derivative e_index (or a constant when index is out of range).
template <int N>
Ad<N> ad_variable(double value, int index) {
  typename Ad<N>::DerType d = Ad<N>::DerType::Zero();
  if (index >= 0 && index < N) d[index] = 1.0;
  return Ad<N>(value, d);
}

// The reduced heel-strike map Δ: (θ1, θ2, θ̇1, θ̇2) just before, with θ3 = θ2 + f and
// θ̇3 = θ̇2 + ḟ, to (θ1, θ2, θ̇1, θ̇2) just after, legs exchanged (as heel_strike()).
template <class S>
std::array<S, 4> reduced_heel_strike(const KneedBiped& model, const S x[4], const KneeReferenceT<S>& f) {
  const S th[3] = {x[0], x[1], x[1] + f.f};
  const S dth[3] = {x[2], x[3], x[3] + f.df};
  Vec8T<S> q;
  q << S(0.0), S(0.0), th[0], th[0], S(0.0), S(0.0), th[2], th[1];  // positions enter via angles only
  const Vec8T<S> v = inelastic_impact_t(model, q, extended_velocity_t(model, th, dth));
  return {th[2], th[0], v[6], v[3]};
}

}  // namespace kneewalk::sim
