#include "analysis/basin_tail.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "analysis/basin.hpp"
#include "analysis/gait.hpp"

namespace kneewalk::analysis {

namespace {
// Differences of the exact Jacobian: central for H (O(h²) ≈ 1e-6 of it), second for T, whose
// step trades its O(h²) truncation against the Jacobian's noise over h² (3e-3 left a remainder
// of 11 s⁴, 1e-2 one of 13 s⁴).
constexpr double kJacobianStep = 1e-3;
constexpr double kSecondStep = 3e-3;
constexpr double kSafety = 2.0;       // on the measured remainder and noise
constexpr double kNoiseFloor = 1e-9;  // the integrator's relative tolerance is 1e-10

// Points on the unit cube's surface (the z max-norm sphere): its corners, where a form of the
// state peaks in the max-norm, and 26 Fibonacci directions pushed out to the faces.
std::vector<Vec3> cube_samples() {
  std::vector<Vec3> u;
  for (int k = 0; k < 8; ++k) u.emplace_back(k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0);
  for (const Vec3& d : fibonacci_sphere(26)) u.push_back(d / d.cwiseAbs().maxCoeff());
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
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k <= j; ++k) {
      Vec3 a = Vec3::Zero(), b = Vec3::Zero();
      a[j] = kSecondStep;
      b[k] = kSecondStep;
      // On the diagonal a − b = 0: the Jacobian there is `at`'s.
      const auto pp = jacobian(a + b), mm = jacobian(-a - b);
      const auto pm = j == k ? at : jacobian(a - b), mp = j == k ? at : jacobian(b - a);
      if (!pp || !pm || !mp || !mm) return std::nullopt;
      t.t_[j][k] = t.t_[k][j] = (pp->second - pm->second - mp->second + mm->second) / (4.0 * kSecondStep * kSecondStep);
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
  const std::vector<Vec3> cube = cube_samples();
  // |V z|₂ over the unit cube peaks at a corner.
  for (const Vec3& c : cube) t.z_to_metric_ = std::max(t.z_to_metric_, (t.v_ * c).norm());
  // kq: max_i Σ_jk |(V⁻¹ ½H[V e_j, V e_k])_i|, the bilinear form's bound in the max-norm.
  Vec3 row_sums = Vec3::Zero();
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = t.v_.col(j), b = t.v_.col(k);
      const Mat3 hb = a[0] * t.h_[0] + a[1] * t.h_[1] + a[2] * t.h_[2];
      row_sums += (0.5 * t.v_inv_ * (hb * b)).cwiseAbs();
    }
  t.kq_ = row_sums.maxCoeff();
  // kc: the same for the trilinear form ⅙ T.
  row_sums.setZero();
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) {
        const Vec3 a = t.v_.col(j), b = t.v_.col(k), c = t.v_.col(l);
        Mat3 tab = Mat3::Zero();
        for (int p = 0; p < 3; ++p)
          for (int q = 0; q < 3; ++q) tab += a[p] * b[q] * t.t_[p][q];
        row_sums += (t.v_inv_ * (tab * c) / 6.0).cwiseAbs();
      }
  t.kc_ = row_sums.maxCoeff();

  // The remainder: at a tiny radius it is the walk's noise, at the entry radius and half of it
  // the quartic term.
  const auto remainder = [&](const Vec3& z) -> std::optional<double> {
    const Vec3 e = t.v_ * z;
    const MapStep m = poincare_map(w, center + e.cwiseProduct(scale));
    if (!m.next) return std::nullopt;
    return t.z_norm(t.relative(*m.next) - t.model(e));
  };
  double noise = 0.0;
  for (const Vec3& u : cube) {
    const auto r = remainder(1e-5 * u);
    if (!r) return std::nullopt;
    noise = std::max(noise, *r);
  }
  t.eta_ = kSafety * std::max(noise, kNoiseFloor);
  const auto largest = [&](double s) -> std::optional<double> {
    double r = 0.0;
    for (const Vec3& u : cube) {
      const auto ru = remainder(s * u);
      if (!ru) return std::nullopt;
      r = std::max(r, *ru);
    }
    return r;
  };
  for (int halvings = 0; halvings < 4; ++halvings, t.entry_ *= 0.5) {
    const auto outer = largest(t.entry_), inner = largest(0.5 * t.entry_);
    if (!outer || !inner) continue;
    // A quartic remainder halves 16-fold with the radius; one growing faster than s⁵ between
    // the two is not yet in its Taylor regime there.
    if (*outer > 32.0 * std::max(*inner, noise)) continue;
    t.k4_ = kSafety * std::max(*outer / std::pow(t.entry_, 4), *inner / std::pow(0.5 * t.entry_, 4));
    return t;
  }
  return std::nullopt;
}

Vec3 BasinTail::model(const Vec3& e) const {
  const Mat3 he = e[0] * h_[0] + e[1] * h_[1] + e[2] * h_[2];
  Mat3 tee = Mat3::Zero();
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) tee += e[j] * e[k] * t_[j][k];
  return c0_ + a_ * e + 0.5 * (he * e) + (tee * e) / 6.0;
}

bool BasinTail::contains(const Vec3& x) const { return z_norm(relative(x)) <= entry_; }

std::optional<BasinTail::Iterate> BasinTail::next(const Iterate& it) const {
  const Vec3 e = relative(it.x);
  const double s = z_norm(e), eps = it.z_bound;
  if (!(s + eps <= entry_)) return std::nullopt;
  // walk − model = A δ + ½ (H[e_w, e_w] − H[e, e]) + ⅙ (T[e_w, e_w, e_w] − T[e, e, e]) +
  // remainder(e_w), δ = e_w − e, |δ| ≤ eps. The quadratic difference is ½ H[δ, e_w + e], at most
  // kq eps (2 s + eps); the cubic one T[δ, e_w, e_w] + T[e, δ, e_w] + T[e, e, δ] over 6, at most
  // kc eps ((s + eps)² + (s + eps) s + s²).
  const double w = s + eps;
  const double grown =
      lambda_ * eps + kq_ * (2.0 * s + eps) * eps + kc_ * eps * (w * w + w * s + s * s) + k4_ * std::pow(w, 4) + eta_;
  return Iterate{center_ + model(e).cwiseProduct(scale_), grown};
}

}  // namespace kneewalk::analysis
