#include "analysis/basin_tail.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "analysis/gait.hpp"

namespace kneewalk::analysis {

namespace {
constexpr double kJacobianStep = 1e-3;  // central differences of the exact Jacobian: O(h²) ≈ 1e-6 of H
constexpr double kSafety = 2.0;         // on the measured remainder and noise
constexpr double kNoiseFloor = 1e-9;    // the integrator's relative tolerance is 1e-10

// Evenly spread points on the unit cube's surface (the z max-norm sphere): its corners, where a
// cubic form in the max-norm peaks, and the Fibonacci sphere pushed out to the faces.
std::vector<Vec3> cube_samples() {
  std::vector<Vec3> u;
  for (int k = 0; k < 8; ++k) u.emplace_back(k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0);
  const int n = 26;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double zc = 1.0 - (2.0 * k + 1.0) / n, r = std::sqrt(std::max(0.0, 1.0 - zc * zc));
    const Vec3 d(r * std::cos(golden * k), r * std::sin(golden * k), zc);
    u.push_back(d / d.cwiseAbs().maxCoeff());
  }
  return u;
}
}  // namespace

std::optional<BasinTail> BasinTail::fit(const sim::Walker& w, const Vec3& center, const Vec3& scale, double entry) {
  BasinTail t;
  t.center_ = center;
  t.scale_ = scale;
  t.entry_ = entry;
  const auto jacobian = [&](const Vec3& e) -> std::optional<std::pair<Vec3, Mat3>> {
    const MapSensitivity m = poincare_map_with_sensitivity(w, center + e.cwiseProduct(scale), false);
    if (!m.map.next) return std::nullopt;
    const Mat3 j = m.d.next.leftCols<3>();
    return std::pair{t.relative(*m.map.next), Mat3(scale.cwiseInverse().asDiagonal() * j * scale.asDiagonal())};
  };
  const auto at = jacobian(Vec3::Zero());
  if (!at) return std::nullopt;
  t.c0_ = at->first;
  t.a_ = at->second;
  for (int j = 0; j < 3; ++j) {
    Vec3 e = Vec3::Zero();
    e[j] = kJacobianStep;
    const auto plus = jacobian(e), minus = jacobian(-e);
    if (!plus || !minus) return std::nullopt;
    t.h_[j] = (plus->second - minus->second) / (2.0 * kJacobianStep);
  }

  const Eigen::EigenSolver<Mat3> es(t.a_);
  const Eigen::Vector3cd mu = es.eigenvalues();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(mu[i].imag()) > 0.0 || !(std::abs(mu[i].real()) < 1.0)) return std::nullopt;
    for (int j = 0; j < i; ++j)
      if (!(std::abs(mu[i].real() - mu[j].real()) > 1e-6)) return std::nullopt;
  }
  t.v_ = es.eigenvectors().real();
  t.v_inv_ = t.v_.inverse();
  t.lambda_ = mu.cwiseAbs().maxCoeff();
  // |V z|₂ over the unit cube peaks at a corner.
  for (const Vec3& c : cube_samples()) t.z_to_metric_ = std::max(t.z_to_metric_, (t.v_ * c).norm());
  // kq: max_i Σ_jk |(V⁻¹ ½H[V e_j, V e_k])_i|, the bilinear form's bound in the max-norm.
  Vec3 row_sums = Vec3::Zero();
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = t.v_.col(j), b = t.v_.col(k);
      const Mat3 hb = a[0] * t.h_[0] + a[1] * t.h_[1] + a[2] * t.h_[2];
      row_sums += (0.5 * t.v_inv_ * (hb * b)).cwiseAbs();
    }
  t.kq_ = row_sums.maxCoeff();

  // The remainder: at a tiny radius it is the walk's noise, at the entry radius and half of it
  // the cubic term.
  const auto remainder = [&](const Vec3& z) -> std::optional<double> {
    const Vec3 e = t.v_ * z;
    const MapStep m = poincare_map(w, center + e.cwiseProduct(scale));
    if (!m.next) return std::nullopt;
    return t.z_norm(t.relative(*m.next) - t.model(e));
  };
  double noise = 0.0;
  for (const Vec3& u : cube_samples()) {
    const auto r = remainder(1e-5 * u);
    if (!r) return std::nullopt;
    noise = std::max(noise, *r);
  }
  t.eta_ = kSafety * std::max(noise, kNoiseFloor);
  double k3 = 0.0;
  for (const double s : {0.5 * entry, entry})
    for (const Vec3& u : cube_samples()) {
      const auto r = remainder(s * u);
      if (!r) return std::nullopt;
      k3 = std::max(k3, *r / (s * s * s));
    }
  t.k3_ = kSafety * k3;
  return t;
}

Vec3 BasinTail::model(const Vec3& e) const {
  const Mat3 he = e[0] * h_[0] + e[1] * h_[1] + e[2] * h_[2];
  return c0_ + a_ * e + 0.5 * (he * e);
}

bool BasinTail::contains(const Vec3& x) const { return z_norm(relative(x)) <= entry_; }

std::optional<BasinTail::Iterate> BasinTail::next(const Iterate& it) const {
  const Vec3 e = relative(it.x);
  const double s = z_norm(e), eps = it.z_bound;
  if (!(s + eps <= entry_)) return std::nullopt;
  // walk − model = A (e_w − e) + ½ (H[e_w, e_w] − H[e, e]) + remainder(e_w), with |e_w − e| ≤ eps:
  // the quadratic difference is ½ H[e_w − e, e_w + e], at most kq eps (2 s + eps).
  const double grown = lambda_ * eps + kq_ * (2.0 * s + eps) * eps + k3_ * std::pow(s + eps, 3) + eta_;
  return Iterate{center_ + model(e).cwiseProduct(scale_), grown};
}

}  // namespace kneewalk::analysis
