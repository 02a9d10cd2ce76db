#include "plot/ticks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace kneewalk::plot {
namespace {

// Multiples of a step m x 10^k, built as (i*m) * 10^k or (i*m) / 10^-k: each
// value then has one rounding, so ticks land on the doubles nearest the decimals.
double multiple(long long i, int m, int k) {
  const double base = static_cast<double>(i) * m;
  return k >= 0 ? base * std::pow(10.0, k) : base / std::pow(10.0, -k);
}

// Fewest decimals (up to 12) at which every value prints exactly enough.
int decimals_needed(const std::vector<double>& values, double scale) {
  for (int d = 0; d < 12; ++d) {
    const double q = std::pow(10.0, d);
    const bool exact = std::all_of(values.begin(), values.end(),
                                   [&](double v) { return std::abs(std::round(v * q) / q - v) <= 1e-9 * scale; });
    if (exact) return d;
  }
  return 12;
}

std::string fixed(double v, int decimals) {
  std::array<char, 64> buf{};
  std::snprintf(buf.data(), buf.size(), "%.*f", decimals, std::abs(v));
  std::string digits = buf.data();
  // The sign goes by the printed digits, so -0.0 and -1e-17 both print "0".
  const bool zero = digits.find_first_not_of("0.") == std::string::npos;
  return (v < 0 && !zero ? "\u2212" : "") + digits;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (lo > hi) std::swap(lo, hi);
  if (lo == hi) return {lo};
  max_ticks = std::max(max_ticks, 2);
  const double span = hi - lo;
  if (!std::isfinite(span)) return {};
  // Try steps from finer than could ever fit upwards; the first that fits is
  // the finest. Counting real multiples (not span / step) matters: 0.05..0.95
  // holds four ticks 0.2 apart although 0.9 / 0.2 + 1 > 5.
  const int k0 = static_cast<int>(std::floor(std::log10(span / max_ticks))) - 1;
  // Tolerance so that ends equal to a tick up to rounding (0.1 .. 0.3) keep it.
  constexpr double eps = 1e-9;
  for (int k = k0;; ++k) {
    for (int m : {1, 2, 5}) {
      const double step = multiple(1, m, k);
      // Beyond 2^53 steps from zero the multiples are no longer distinct doubles.
      if (std::max(std::abs(lo), std::abs(hi)) / step > 9e15) continue;
      const auto first = static_cast<long long>(std::ceil(lo / step - eps));
      const auto last = static_cast<long long>(std::floor(hi / step + eps));
      if (last - first + 1 > max_ticks) continue;
      std::vector<double> ticks;
      for (long long i = first; i <= last; ++i) ticks.push_back(multiple(i, m, k));
      return ticks;
    }
  }
}

TickLabels format_ticks(const std::vector<double>& ticks) {
  double max_abs = 0.0;
  for (double v : ticks) max_abs = std::max(max_abs, std::abs(v));
  TickLabels out;
  std::vector<double> values = ticks;
  if (max_abs >= 1e5 || (max_abs > 0.0 && max_abs < 1e-3)) {
    const int e = static_cast<int>(std::floor(std::log10(max_abs)));
    for (double& v : values) v /= std::pow(10.0, e);
    max_abs /= std::pow(10.0, e);
    out.multiplier = "\u00d710<sup>" + (e < 0 ? "\u2212" + std::to_string(-e) : std::to_string(e)) + "</sup>";
  }
  const int d = decimals_needed(values, std::max(max_abs, 1e-300));
  for (double v : values) out.text.push_back(fixed(v, d));
  return out;
}

}  // namespace kneewalk::plot
