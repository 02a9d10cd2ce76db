#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "plot/ticks.hpp"

namespace kneewalk::plot {
namespace {

using V = std::vector<double>;

TEST(NiceTicks, UnitRange) {
  EXPECT_EQ(nice_ticks(0, 1, 6), (V{0, 0.2, 0.4, 0.6, 0.8, 1}));
  EXPECT_EQ(nice_ticks(0, 1, 11), (V{0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1}));
  // 0.25 is not a 1-2-5 step, so five ticks are not possible: three it is.
  EXPECT_EQ(nice_ticks(0, 1, 5), (V{0, 0.5, 1}));
}

TEST(NiceTicks, CountsRealMultiplesNotSpanOverStep) {
  // 0.9 / 0.2 suggests too many, but only four multiples of 0.2 lie inside.
  EXPECT_EQ(nice_ticks(0.05, 0.95, 5), (V{0.2, 0.4, 0.6, 0.8}));
}

TEST(NiceTicks, ValuesAreTheNearestDoubles) {
  const V t = nice_ticks(0.1, 0.3, 3);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[2], 0.3);  // not 3 * 0.1 = 0.30000000000000004
  EXPECT_EQ(t[0], 0.1);
}

TEST(NiceTicks, NegativeAndMixedSigns) {
  EXPECT_EQ(nice_ticks(-3.7, 2.2, 7), (V{-3, -2, -1, 0, 1, 2}));
  EXPECT_EQ(nice_ticks(-1, -0.2, 5), (V{-1, -0.8, -0.6, -0.4, -0.2}));
  EXPECT_EQ(nice_ticks(-250, 250, 6), (V{-200, -100, 0, 100, 200}));
}

TEST(NiceTicks, TinyAndLarge) {
  const V tiny = nice_ticks(1e-9, 5e-9, 5);
  ASSERT_EQ(tiny.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(tiny[i], (i + 1) * 1e-9);
  EXPECT_EQ(nice_ticks(0, 3.2e6, 5), (V{0, 1e6, 2e6, 3e6}));
  EXPECT_EQ(nice_ticks(1e12, 1.00000000005e12, 6),
            (V{1e12, 1.00000000001e12, 1.00000000002e12, 1.00000000003e12, 1.00000000004e12, 1.00000000005e12}));
}

TEST(NiceTicks, DegenerateInput) {
  EXPECT_EQ(nice_ticks(1, 0, 6), nice_ticks(0, 1, 6));
  EXPECT_EQ(nice_ticks(2.5, 2.5, 6), V{2.5});
  EXPECT_TRUE(nice_ticks(NAN, 1, 6).empty());
  EXPECT_TRUE(nice_ticks(0, INFINITY, 6).empty());
  EXPECT_EQ(nice_ticks(0, 1, 0), nice_ticks(0, 1, 2));
}

// Over many ranges: within bounds, never too many, steps 1-2-5, and the step
// is the finest one allowed.
TEST(NiceTicks, PropertiesOverRandomRanges) {
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int trial = 0; trial < 2000; ++trial) {
    const double scale = std::pow(10.0, std::floor(next() * 16) - 8);
    const double lo = (next() - 0.5) * 10 * scale;
    const double hi = lo + (0.01 + next() * 10) * scale;
    const int max_ticks = 2 + static_cast<int>(next() * 10);
    const V t = nice_ticks(lo, hi, max_ticks);
    ASSERT_GE(t.size(), 1u);
    ASSERT_LE(static_cast<int>(t.size()), max_ticks) << lo << " " << hi;
    const double tol = 1e-9 * (hi - lo);
    EXPECT_GE(t.front(), lo - tol);
    EXPECT_LE(t.back(), hi + tol);
    if (t.size() < 2) continue;
    const double step = t[1] - t[0];
    const double e = std::floor(std::log10(step) + 1e-9);
    const double m = step / std::pow(10.0, e);
    EXPECT_TRUE(std::abs(m - 1) < 1e-6 || std::abs(m - 2) < 1e-6 || std::abs(m - 5) < 1e-6) << step;
    // The next finer 1-2-5 step would not fit.
    const double finer = std::abs(m - 1) < 1e-6 ? 0.5 * step : std::abs(m - 2) < 1e-6 ? 0.5 * step : 0.4 * step;
    const double finer_count = std::floor(hi / finer + 1e-9) - std::ceil(lo / finer - 1e-9) + 1;
    EXPECT_GT(finer_count, max_ticks) << lo << " " << hi << " step " << step;
  }
}

using S = std::vector<std::string>;

TEST(FormatTicks, NoFloatingNoise) {
  EXPECT_EQ(format_ticks({0, 0.1, 0.2, 0.1 + 0.2}).text, (S{"0.0", "0.1", "0.2", "0.3"}));
  EXPECT_EQ(format_ticks({0, 5, 10}).text, (S{"0", "5", "10"}));
  EXPECT_EQ(format_ticks({0, 0.25, 0.5}).text, (S{"0.00", "0.25", "0.50"}));
  EXPECT_EQ(format_ticks({0, 0.25, 0.5}).multiplier, "");
}

TEST(FormatTicks, UnicodeMinusAndNoNegativeZero) {
  EXPECT_EQ(format_ticks({-0.5, -0.0, 0.5}).text, (S{"\u22120.5", "0.0", "0.5"}));
  EXPECT_EQ(format_ticks({-1e-17, 1}).text, (S{"0", "1"}));
}

TEST(FormatTicks, MultiplierForExtremeMagnitudes) {
  const TickLabels large = format_ticks({0, 1e6, 2e6});
  EXPECT_EQ(large.text, (S{"0", "1", "2"}));
  EXPECT_EQ(large.multiplier, "\u00d710<sup>6</sup>");
  const TickLabels tiny = format_ticks({-4e-5, -2e-5, 0, 2e-5});
  EXPECT_EQ(tiny.text, (S{"\u22124", "\u22122", "0", "2"}));
  EXPECT_EQ(tiny.multiplier, "\u00d710<sup>\u22125</sup>");
  EXPECT_EQ(format_ticks({1.5e5, 2e5}).text, (S{"1.5", "2.0"}));
}

}  // namespace
}  // namespace kneewalk::plot
