#pragma once
// A knee flexion of one's own, sampled: a table of (t_i, f_i), i = 0..n, through the periodic
// cubic spline of period T_set = t_n. The spline is C² everywhere (across the period too) and
// piecewise cubic, so f, ḟ and f̈ are exact at every t and the variational equations, the exact
// Jacobian and the sensitivities carry through it unchanged.
//
// A step starts with the knee locked and locks it again at T_set, so the table must start and
// end straight (f_0 = f_n = 0) and the spline must arrive there flat: the simulator takes ḟ = 0
// at both ends (sim/variational.hpp), and a slope |ḟ| ≤ kMaxEndSlope is the most it admits.
// Flexion stays inside the knee's range |f| < π (beyond it the shank passes through the thigh),
// at the samples and at the spline's extrema between them. Like the Bézier family, the table is
// defined on s = t/T_set, so a change of T_set stretches it in time (the T_set sensitivity).
#include <cstddef>
#include <vector>

namespace kneewalk {

class KneeTable {
 public:
  // 1e-3 rad/s: the knee's rate jumps by at most this at the start and the lock of a step, which
  // changes the walker's kinetic energy by below 1e-7 J (the step's is of order 10 J).
  static constexpr double kMaxEndSlope = 1e-3;
  static constexpr std::size_t kMinSamples = 4, kMaxSamples = 100000;

  // Throws ParameterError naming the sample (or the interval between two) at fault: times not
  // starting at 0 or not increasing, an angle outside the knee's range or not 0 at the ends, too
  // few or too many samples, a spline leaving the range or arriving with a slope.
  KneeTable(std::vector<double> t, std::vector<double> angle);

  double period() const { return t_.back(); }
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& angles() const { return f_; }
  const std::vector<double>& knots() const { return s_; }  // t_i / T_set
  // The spline's slope at t = 0 (and, being periodic, at T_set) [rad/s].
  double end_slope() const;

  // The interval i with s_i ≤ s < s_{i+1} (the last one for s = 1), s = t/T_set ∈ [0, 1].
  std::size_t interval(double s) const;
  // f and its first two derivatives in s at s in interval i, generic in the scalar (forward-mode AD).
  template <class S>
  void at(std::size_t i, const S& s, S& f, S& fs, S& fss) const {
    const double h = s_[i + 1] - s_[i];
    const S b = (s - s_[i]) / h, a = 1.0 - b;
    f = a * f_[i] + b * f_[i + 1] + ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * (h * h / 6.0);
    fs = (f_[i + 1] - f_[i]) / h + ((1.0 - 3.0 * a * a) * m_[i] + (3.0 * b * b - 1.0) * m_[i + 1]) * (h / 6.0);
    fss = a * m_[i] + b * m_[i + 1];
  }

  bool operator==(const KneeTable& o) const { return t_ == o.t_ && f_ == o.f_; }

 private:
  std::vector<double> t_, f_;  // the samples as given [s], [rad]
  std::vector<double> s_;      // t_i / T_set
  std::vector<double> m_;      // d²f/ds² at the knots (m_n = m_0)
};

}  // namespace kneewalk
