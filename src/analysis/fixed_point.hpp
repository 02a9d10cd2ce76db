#pragma once
// Fixed points of a Poincaré map by Newton's method, and their Floquet multipliers. Generic in
// the map: a callable Vec -> optional<MapValue> that gives the map with its Jacobian (exact, from
// variational equations), or Vec -> optional<Vec> with a central-difference Jacobian.
#include <algorithm>
#include <complex>
#include <optional>
#include <vector>

#include <Eigen/Dense>

namespace kneewalk::analysis {

struct NewtonOptions {
  int max_iterations = 20;
  double tolerance = 1e-11;  // on |P(x) − x|
  double fd_step = 4e-4;     // maps without a Jacobian: Richardson-extrapolated central differences (jacobian())
  double max_update = 0.2;   // damping: largest Newton step norm
};

template <int N>
struct FixedPoint {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  bool converged = false;
  Vec x = Vec::Zero();
  Mat jacobian = Mat::Zero();
  std::vector<std::complex<double>> multipliers;  // eigenvalues of the Jacobian, largest |·| first
  int iterations = 0;
  double residual = 0.0;
  double spectral_radius() const { return multipliers.empty() ? 0.0 : std::abs(multipliers[0]); }
  bool stable() const { return converged && spectral_radius() < 1.0; }
};

// Jacobian of P at x by central differences at steps h and h/2, Richardson-extrapolated:
// the O(h²) truncation cancels, so h can be large enough that the integrator's noise in P
// (~1e-11 at tight tolerance) contributes only ~1e-11/h. nullopt if P fails at any probe.
template <int N, class Map>
std::optional<Eigen::Matrix<double, N, N>> jacobian(Map&& P, const Eigen::Matrix<double, N, 1>& x, double rel_step) {
  Eigen::Matrix<double, N, N> J;
  for (int j = 0; j < N; ++j) {
    const double h = rel_step * std::max(1.0, std::abs(x[j]));
    Eigen::Matrix<double, N, 1> d[2];
    for (int k = 0; k < 2; ++k) {
      const double hk = k == 0 ? h : h / 2;
      Eigen::Matrix<double, N, 1> xp = x, xm = x;
      xp[j] += hk;
      xm[j] -= hk;
      const auto fp = P(xp);
      const auto fm = P(xm);
      if (!fp || !fm) return std::nullopt;
      d[k] = (*fp - *fm) / (2.0 * hk);
    }
    J.col(j) = (4.0 * d[1] - d[0]) / 3.0;
  }
  return J;
}

template <int N>
std::vector<std::complex<double>> multipliers_of(const Eigen::Matrix<double, N, N>& J) {
  Eigen::EigenSolver<Eigen::Matrix<double, N, N>> es(J, false);
  std::vector<std::complex<double>> mu(es.eigenvalues().data(), es.eigenvalues().data() + N);
  std::sort(mu.begin(), mu.end(), [](auto a, auto b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    return a.imag() > b.imag();  // deterministic order within a conjugate pair
  });
  return mu;
}

template <int N>
struct MapValue {
  Eigen::Matrix<double, N, 1> value;
  Eigen::Matrix<double, N, N> jacobian;
};

// Newton iteration on F(x) = P(x) − x; PJ(x) returns P(x) with its Jacobian, or nullopt.
template <int N, class MapWithJacobian>
FixedPoint<N> newton_fixed_point_exact(MapWithJacobian&& PJ, Eigen::Matrix<double, N, 1> x,
                                       const NewtonOptions& opt = {}) {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  FixedPoint<N> fp;
  for (int it = 0; it < opt.max_iterations; ++it) {
    fp.iterations = it + 1;
    const std::optional<MapValue<N>> px = PJ(x);
    if (!px) return fp;
    const Vec F = px->value - x;
    fp.residual = F.norm();
    fp.x = x;
    fp.jacobian = px->jacobian;
    if (fp.residual < opt.tolerance) {
      fp.converged = true;
      break;
    }
    Vec dx = (px->jacobian - Mat::Identity()).fullPivLu().solve(-F);
    if (dx.norm() > opt.max_update) dx *= opt.max_update / dx.norm();
    x += dx;
  }
  if (fp.converged) fp.multipliers = multipliers_of<N>(fp.jacobian);
  return fp;
}

// The same with the map alone; its Jacobian by jacobian() at opt.fd_step.
template <int N, class Map>
FixedPoint<N> newton_fixed_point(Map&& P, Eigen::Matrix<double, N, 1> x, const NewtonOptions& opt = {}) {
  using Vec = Eigen::Matrix<double, N, 1>;
  auto PJ = [&](const Vec& at) -> std::optional<MapValue<N>> {
    const std::optional<Vec> px = P(at);
    if (!px) return std::nullopt;
    const auto J = jacobian<N>(P, at, opt.fd_step);
    if (!J) return std::nullopt;
    return MapValue<N>{*px, *J};
  };
  return newton_fixed_point_exact<N>(PJ, x, opt);
}

}  // namespace kneewalk::analysis
