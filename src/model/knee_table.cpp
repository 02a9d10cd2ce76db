#include "model/knee_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "model/fields.hpp"
#include "model/params.hpp"

namespace kneewalk {

namespace {

[[noreturn]] void reject(const std::string& where, const std::string& what) {
  throw ParameterError("invalid knee table: " + where + ": " + what);
}

std::string sample(std::size_t i, double t) {
  return "sample " + std::to_string(i) + " (t = " + format_number(t) + ")";
}

// Solves the cyclic tridiagonal system lower[i] x[i-1] + diag[i] x[i] + upper[i] x[i+1] = r[i],
// indices mod n (n ≥ 3), by the Thomas algorithm and a Sherman–Morrison correction for the two
// corner entries.
std::vector<double> solve_cyclic(const std::vector<double>& lower, std::vector<double> diag,
                                 const std::vector<double>& upper, const std::vector<double>& r) {
  const std::size_t n = diag.size();
  const double corner_top = lower[0], corner_bottom = upper[n - 1];
  const double gamma = -diag[0];
  diag[0] -= gamma;
  diag[n - 1] -= corner_bottom * corner_top / gamma;
  auto thomas = [&](std::vector<double> rhs) {
    std::vector<double> c(n);
    double d = diag[0];
    rhs[0] /= d;
    c[0] = upper[0] / d;
    for (std::size_t i = 1; i < n; ++i) {
      d = diag[i] - lower[i] * c[i - 1];
      c[i] = i + 1 < n ? upper[i] / d : 0.0;
      rhs[i] = (rhs[i] - lower[i] * rhs[i - 1]) / d;
    }
    for (std::size_t i = n - 1; i-- > 0;) rhs[i] -= c[i] * rhs[i + 1];
    return rhs;
  };
  std::vector<double> x = thomas(r);
  std::vector<double> u(n, 0.0);
  u[0] = gamma;
  u[n - 1] = corner_bottom;
  const std::vector<double> z = thomas(u);
  const double k = (x[0] + corner_top * x[n - 1] / gamma) / (1.0 + z[0] + corner_top * z[n - 1] / gamma);
  for (std::size_t i = 0; i < n; ++i) x[i] -= k * z[i];
  return x;
}

}  // namespace

KneeTable::KneeTable(std::vector<double> t, std::vector<double> angle) : t_(std::move(t)), f_(std::move(angle)) {
  if (t_.size() != f_.size())
    reject("columns", std::to_string(t_.size()) + " times but " + std::to_string(f_.size()) + " angles");
  const std::size_t count = t_.size();
  if (count < kMinSamples || count > kMaxSamples)
    reject("size", std::to_string(count) + " samples; expected " + std::to_string(kMinSamples) + " to " +
                       std::to_string(kMaxSamples));
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(t_[i]) || !std::isfinite(f_[i])) reject(sample(i, t_[i]), "not a finite number");
    if (i == 0 && t_[0] != 0.0) reject(sample(0, t_[0]), "the table starts at t = 0 (the heel strike)");
    if (i > 0 && !(t_[i] > t_[i - 1]))
      reject(sample(i, t_[i]),
             "times must increase (sample " + std::to_string(i - 1) + " is at t = " + format_number(t_[i - 1]) + ")");
    if (!(std::abs(f_[i]) < std::numbers::pi))
      reject(sample(i, t_[i]), "flexion " + format_number(f_[i]) + " rad is outside (-pi, pi)");
  }
  if (f_.front() != 0.0) reject(sample(0, 0.0), "the knee starts the step locked: the angle must be 0");
  if (f_.back() != 0.0) reject(sample(count - 1, t_.back()), "the knee locks at T_set: the angle must be 0");

  const std::size_t n = count - 1;  // intervals; the unknowns m_0..m_{n-1}, m_n = m_0
  s_.resize(count);
  for (std::size_t i = 0; i < count; ++i) s_[i] = t_[i] / t_.back();
  s_.back() = 1.0;
  std::vector<double> h(n), lower(n), diag(n), upper(n), rhs(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = s_[i + 1] - s_[i];
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    lower[i] = h[prev] / 6.0;
    diag[i] = (h[prev] + h[i]) / 3.0;
    upper[i] = h[i] / 6.0;
    rhs[i] = (f_[i + 1] - f_[i]) / h[i] - (f_[i] - f_[prev]) / h[prev];
  }
  m_ = solve_cyclic(lower, diag, upper, rhs);
  m_.push_back(m_.front());

  if (std::abs(end_slope()) > kMaxEndSlope)
    reject("ends", "the spline leaves t = 0 and arrives at T_set with slope " + format_number(end_slope()) +
                       " rad/s; the knee is locked there (|slope| <= 0.001): flatten the first and last samples");
  // The extrema between samples: roots of the quadratic f_s(b) = 0 on b ∈ (0, 1).
  for (std::size_t i = 0; i < n; ++i) {
    const double A = 0.5 * h[i] * (m_[i + 1] - m_[i]), B = h[i] * m_[i];
    const double C = (f_[i + 1] - f_[i]) / h[i] - h[i] * (2.0 * m_[i] + m_[i + 1]) / 6.0;
    std::vector<double> roots;
    if (A == 0.0) {
      if (B != 0.0) roots.push_back(-C / B);
    } else if (const double disc = B * B - 4.0 * A * C; disc >= 0.0) {
      const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
      roots.push_back(q / A);
      if (q != 0.0) roots.push_back(C / q);
    }
    for (double b : roots) {
      if (!(b > 0.0 && b < 1.0)) continue;
      double f, fs, fss;
      at(i, s_[i] + b * h[i], f, fs, fss);
      if (!(std::abs(f) < std::numbers::pi))
        reject("samples " + std::to_string(i) + "-" + std::to_string(i + 1),
               "the spline between them reaches flexion " + format_number(f) + " rad, outside (-pi, pi)");
    }
  }
}

double KneeTable::end_slope() const {
  const double h = s_[1] - s_[0];
  return ((f_[1] - f_[0]) / h - h * (2.0 * m_[0] + m_[1]) / 6.0) / period();
}

std::size_t KneeTable::interval(double s) const {
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  const std::size_t i = it == s_.begin() ? 0 : static_cast<std::size_t>(it - s_.begin()) - 1;
  return std::min(i, s_.size() - 2);
}

}  // namespace kneewalk
