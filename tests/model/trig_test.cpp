// sincos_of and sincos2 against long double sinl/cosl: the error bound the header states, the
// quadrant boundaries, arguments next to multiples of π/2 (where the reduction cancels), libm's
// values beyond the range, and the lanes' independence that callers rely on to pair angles.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "model/kneed_biped.hpp"
#include "model/trig.hpp"

namespace kneewalk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// |got − exact| in units of the last place of the double nearest `exact`.
double ulp_error(double got, long double exact) {
  const double nearest = static_cast<double>(exact);
  if (nearest == 0.0) return got == 0.0 ? 0.0 : kInf;
  int exponent = 0;
  std::frexp(nearest, &exponent);
  const long double ulp = std::ldexp(1.0L, exponent - std::numeric_limits<double>::digits);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

struct WorstError {
  double sin = 0.0, cos = 0.0;
  void add(double x) {
    const SinCos sc = sincos_of(x);
    const long double xl = x;
    sin = std::max(sin, ulp_error(sc.s, std::sin(xl)));
    cos = std::max(cos, ulp_error(sc.c, std::cos(xl)));
  }
};

TEST(SinCos, WithinOneUlpOnRandomAngles) {
  std::mt19937_64 gen(20261217);
  std::uniform_real_distribution<double> legs(-4.0, 4.0), wide(-64.0, 64.0);
  WorstError worst;
  for (int i = 0; i < 500000; ++i) {
    worst.add(legs(gen));
    worst.add(wide(gen));
  }
  EXPECT_LT(worst.sin, 1.0);
  EXPECT_LT(worst.cos, 1.0);
}

TEST(SinCos, WithinOneUlpNextToMultiplesOfHalfPiAndAtQuadrantBoundaries) {
  WorstError worst;
  for (int k = -40; k <= 40; ++k)
    for (const double centre : {k * std::numbers::pi / 2, k * std::numbers::pi / 2 + std::numbers::pi / 4}) {
      double below = centre, above = centre;
      for (int n = 0; n < 64; ++n) {
        worst.add(below);
        worst.add(above);
        below = std::nextafter(below, -kInf);
        above = std::nextafter(above, kInf);
      }
    }
  EXPECT_LT(worst.sin, 1.0);
  EXPECT_LT(worst.cos, 1.0);
}

TEST(SinCos, ExactAtZeroWithItsSign) {
  const SinCos minus = sincos_of(-0.0);
  EXPECT_EQ(minus.s, 0.0);
  EXPECT_TRUE(std::signbit(minus.s));
  EXPECT_EQ(minus.c, 1.0);
  EXPECT_EQ(sincos_of(0.0).c, 1.0);
}

TEST(SinCos, EachLaneOfAPairIsTheScalarResultWhateverItsPartner) {
  std::mt19937_64 gen(20261218);
  std::uniform_real_distribution<double> legs(-4.0, 4.0);
  const double partners[] = {0.0, -0.0, 1e-30, 3.0, -70.0, 1e300, kInf, std::nan("")};
  auto same = [](double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) || (std::isnan(a) && std::isnan(b));
  };
  for (int i = 0; i < 20000; ++i) {
    const double a = legs(gen), b = i % 2 ? legs(gen) : partners[i / 2 % std::size(partners)];
    const SinCos2 pair = sincos2(a, b);
    const SinCos sa = sincos_of(a), sb = sincos_of(b);
    ASSERT_TRUE(same(pair.s[0], sa.s) && same(pair.c[0], sa.c)) << a << " beside " << b;
    ASSERT_TRUE(same(pair.s[1], sb.s) && same(pair.c[1], sb.c)) << b << " beside " << a;
  }
}

TEST(SinCosSmall, SineWithinOneUlpAndCosineLessOneWithinThree) {
  std::mt19937_64 gen(20261218);
  std::uniform_real_distribution<double> small(-kSmallAngle, kSmallAngle);
  double worst_sin = 0.0, worst_cosm1 = 0.0;
  auto check = [&](double d) {
    const SinCosm1 r = sin_cosm1_small(Double2{d, -d});
    const long double dl = d;
    worst_sin = std::max({worst_sin, ulp_error(r.s[0], std::sin(dl)), ulp_error(r.s[1], -std::sin(dl))});
    // cos d − 1 = −2 sin²(d/2), free of cancellation in long double too.
    const long double half = std::sin(dl / 2);
    worst_cosm1 = std::max(worst_cosm1, ulp_error(r.cm1[0], -2 * half * half));
  };
  for (int i = 0; i < 200000; ++i) check(small(gen));
  for (const double d : {kSmallAngle, 1e-9, 1e-300}) check(d);
  EXPECT_LT(worst_sin, 1.0);
  // d² rounds before the series: cos d − 1 is within 3 ulp of itself, a term below 2^-3 beside
  // the 1 it corrects in trig_near.
  EXPECT_LT(worst_cosm1, 3.0);
  RecordProperty("worst_sin_ulp", std::to_string(worst_sin));
  RecordProperty("worst_cosm1_ulp", std::to_string(worst_cosm1));
}

// The stages' trig from the step's start: within 2^-52 absolute of the exact values of th, the
// angles themselves, for anchors over the walker's range and every difference up to the limit.
TEST(TrigNear, WithinTwoToTheMinus52AbsoluteOfTheAngles) {
  std::mt19937_64 gen(20261219);
  std::uniform_real_distribution<double> anchor(-3.2, 3.2), step(-kSmallAngle, kSmallAngle);
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double from[3] = {anchor(gen), anchor(gen), anchor(gen)};
    const double th[3] = {from[0] + step(gen), from[1] + step(gen), from[2] + step(gen)};
    AngleTrig near;
    ASSERT_TRUE(trig_near(from, AngleTrig(from), th, near));
    for (int j = 0; j < 3; ++j) {
      const long double x = th[j];
      worst = std::max({worst, static_cast<double>(std::fabs(near.sn[j] - std::sin(x))),
                        static_cast<double>(std::fabs(near.cs[j] - std::cos(x)))});
    }
  }
  EXPECT_LT(worst, 0x1p-52);
  EXPECT_GT(worst, 0.0);
  RecordProperty("worst_abs_error_in_units_of_2^-53", std::to_string(worst / 0x1p-53));
}

TEST(TrigNear, RefusesDifferencesBeyondTheLimitAndNonFiniteAngles) {
  const double from[3] = {0.1, -0.2, 0.3};
  const AngleTrig at_from(from);
  AngleTrig out = at_from;
  for (const double far : {from[2] + kSmallAngle * 1.0001, std::nan(""), kInf}) {
    const double th[3] = {0.1, -0.2, far};
    EXPECT_FALSE(trig_near(from, at_from, th, out)) << far;
  }
  const double same[3] = {0.1, -0.2, 0.3};
  ASSERT_TRUE(trig_near(from, at_from, same, out));
  for (int j = 0; j < 3; ++j) {  // d = 0: the anchor's own values
    EXPECT_EQ(out.sn[j], at_from.sn[j]);
    EXPECT_EQ(out.cs[j], at_from.cs[j]);
  }
}

TEST(SinCos, IsLibmBeyondItsRangeAndForNonFiniteArguments) {
  for (const double x : {64.000001, -100.0, 1e6, 1e300, kInf, -kInf}) {
    const SinCos sc = sincos_of(x);
    EXPECT_TRUE(sc.s == std::sin(x) || (std::isnan(sc.s) && std::isnan(std::sin(x)))) << x;
    EXPECT_TRUE(sc.c == std::cos(x) || (std::isnan(sc.c) && std::isnan(std::cos(x)))) << x;
  }
  EXPECT_TRUE(std::isnan(sincos_of(std::nan("")).s));
  EXPECT_TRUE(std::isnan(sincos_of(std::nan("")).c));
}

}  // namespace
}  // namespace kneewalk
