#pragma once
// Sines and cosines for the simulator's inner loop. A walking step is latency-bound: DOP853's
// stages wait on one another, and each waits on the trig of its angles. Two ways in:
//   sincos2         two angles per call, any angles (GCC vector extensions, two lanes of an SSE2
//                   register on baseline x86-64, with no FMA contraction there): half of glibc's
//                   instructions per angle at about its latency;
//   sin_cosm1_small sin d and cos d − 1 of a small d, for the trig of an angle from that of a
//                   nearby one (trig_near in model/kneed_biped.hpp): no range reduction and a
//                   shorter series, so a shorter wait.
// Each lane is computed on its own: sincos2(a, b) gives, bit for bit, sincos_of(a) and
// sincos_of(b), whatever the pairing, which lets callers pair angles freely.
//
// sincos2 is within 1 ulp of the exact values for |x| ≤ 64 (tests/model/trig_test.cpp measures
// the error against long double: 0.85 ulp at most, libm's 0.52); beyond that, and for non-finite
// x, it is libm's sin and cos.
//
// How: x = k π/2 + r with |r| ≤ π/4, k the nearest integer to x·2/π. π/2 is taken in three
// parts (Cody–Waite; the first two have 33 significant bits, so k times them is exact for
// |k| < 2^20), and r is carried as a head and a tail, so that it stays exact to ~2^-100 however
// close x lies to a multiple of π/2. sin r and cos r are their Taylor series to r^17 and r^16,
// truncated below 2^-60 relative on |r| ≤ π/4; the cosine's leading 1 − r²/2 is added with its
// rounding error carried. The quadrant k mod 4 permutes and signs the pair.
#include <bit>
#include <cmath>
#include <cstdint>

namespace kneewalk {

namespace detail {
// ±1/n!, the sign of the n-th Taylor term of sin (n odd) or cos (n even); n! is exact in a double
// up to 18!, so each is 1/n! correctly rounded.
constexpr double taylor(int n) {
  double factorial = 1.0;
  for (int i = 2; i <= n; ++i) factorial *= i;
  return ((n / 2) % 2 ? -1.0 : 1.0) / factorial;
}
}  // namespace detail

using Double2 = double __attribute__((vector_size(16)));
using Int2 = std::int64_t __attribute__((vector_size(16)));

struct SinCos {
  double s, c;
};
struct SinCos2 {
  Double2 s, c;
};

namespace detail {
template <int N>
constexpr double kTaylor = taylor(N);  // evaluated at compile time
constexpr Double2 splat(double v) { return Double2{v, v}; }
// c_N + c_{N+2} z, the pairs of Estrin's scheme.
template <int N>
Double2 taylor_pair(Double2 z) {
  return splat(kTaylor<N>) + z * splat(kTaylor<N + 2>);
}
}  // namespace detail

inline SinCos2 sincos2(double a, double b) {
  using detail::splat;
  const Double2 x = {a, b};
  constexpr std::int64_t kSignBit = std::int64_t{1} << 63;
  const Double2 ax = std::bit_cast<Double2>(std::bit_cast<Int2>(x) & ~kSignBit);
  const Int2 in_range = ax <= splat(64.0);  // false for NaN
  const Double2 xr = std::bit_cast<Double2>(std::bit_cast<Int2>(x) & in_range);

  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kPio2Hi = 0x1.921fb54400000p+0, kPio2Mid = 0x1.0b4611a600000p-34, kPio2Lo = 0x1.3198a2e037073p-69;
  // Rounds x·2/π to the nearest integer: adding 1.5·2^52 leaves it in the low mantissa bits.
  constexpr double kShift = 0x1.8p52;
  const Double2 shifted = xr * splat(kTwoOverPi) + splat(kShift);
  const Int2 quadrant = std::bit_cast<Int2>(shifted);
  const Double2 k = shifted - splat(kShift);
  // x − k·π/2 as r + r_lo: the first difference is exact (Sterbenz), the second's rounding
  // error is recovered (|k·kPio2Mid| < 2^-28 ≤ |head| unless k = 0, when both vanish).
  const Double2 head = xr - k * splat(kPio2Hi);
  const Double2 r = head - k * splat(kPio2Mid);
  const Double2 r_lo = ((head - r) - k * splat(kPio2Mid)) - k * splat(kPio2Lo);

  const Double2 z = r * r, z2 = z * z, z4 = z2 * z2;
  // sin r = r + r z Σ_i s_i z^i (i < 8), cos r = 1 − z/2 + z² Σ_i c_i z^i (i < 7), the sums by
  // Estrin's scheme: pairs, then pairs of pairs, a third of Horner's latency.
  using detail::kTaylor;
  using detail::taylor_pair;
  const Double2 sin_tail =
      (taylor_pair<3>(z) + z2 * taylor_pair<7>(z)) + z4 * (taylor_pair<11>(z) + z2 * taylor_pair<15>(z));
  const Double2 cos_tail =
      (taylor_pair<4>(z) + z2 * taylor_pair<8>(z)) + z4 * (taylor_pair<12>(z) + z2 * splat(kTaylor<16>));
  // To first order in r_lo: sin(r + r_lo) = sin r + r_lo cos r, cos(r + r_lo) = cos r − r_lo sin r.
  const Double2 half_z = splat(0.5) * z;
  const Double2 sin_r = r + (r * z * sin_tail + r_lo * (splat(1.0) - half_z));
  const Double2 w = splat(1.0) - half_z;
  const Double2 cos_r = w + (((splat(1.0) - w) - half_z) + (z * z * cos_tail - r * r_lo));

  // The quadrant's bits as masks by shifts alone (SSE2 has no 64-bit compare): bit 0 swaps the
  // pair, bit 1 negates the sine, bit 1 of quadrant + 1 the cosine.
  const Int2 swap = -(quadrant & 1);
  const Int2 sin_r_bits = std::bit_cast<Int2>(sin_r), cos_r_bits = std::bit_cast<Int2>(cos_r);
  const Int2 s0 = (cos_r_bits & swap) | (sin_r_bits & ~swap), c0 = (sin_r_bits & swap) | (cos_r_bits & ~swap);
  SinCos2 out;
  out.s = std::bit_cast<Double2>(s0 ^ ((quadrant & 2) << 62));
  out.c = std::bit_cast<Double2>(c0 ^ (((quadrant + 1) & 2) << 62));
  // Both correctly rounded below 2^-27, and the sign of a zero kept.
  const Int2 tiny = ax < splat(0x1p-27);
  out.s = std::bit_cast<Double2>((std::bit_cast<Int2>(x) & tiny) | (std::bit_cast<Int2>(out.s) & ~tiny));
  out.c = std::bit_cast<Double2>((std::bit_cast<Int2>(splat(1.0)) & tiny) | (std::bit_cast<Int2>(out.c) & ~tiny));
  if (__builtin_expect(!(in_range[0] && in_range[1]), 0))
    for (int i = 0; i < 2; ++i)
      if (!in_range[i]) {
        out.s[i] = std::sin(x[i]);
        out.c[i] = std::cos(x[i]);
      }
  return out;
}

// sin d and cos d − 1 for |d| ≤ kSmallAngle, two lanes: the Taylor series to d^15 and d^16
// (the first term left out is below 2^-64 relative there), with no range reduction. sin d is
// within 1 ulp, cos d − 1 within 3 (d² rounds first);
// tests/model/trig_test.cpp measures both. Meaningless beyond the limit: callers check it
// (trig_near in model/kneed_biped.hpp).
constexpr double kSmallAngle = 0.5;
struct SinCosm1 {
  Double2 s, cm1;
};
inline SinCosm1 sin_cosm1_small(Double2 d) {
  using detail::kTaylor;
  using detail::splat;
  using detail::taylor_pair;
  const Double2 z = d * d, z2 = z * z, z4 = z2 * z2;
  // sin d = d + d z (s3 + s5 z + … + s15 z^6), cos d − 1 = z (c2 + c4 z + … + c16 z^7).
  const Double2 sin_tail =
      (taylor_pair<3>(z) + z2 * taylor_pair<7>(z)) + z4 * (taylor_pair<11>(z) + z2 * splat(kTaylor<15>));
  const Double2 cos_tail =
      (taylor_pair<2>(z) + z2 * taylor_pair<6>(z)) + z4 * (taylor_pair<10>(z) + z2 * taylor_pair<14>(z));
  return {d + d * z * sin_tail, z * cos_tail};
}

inline SinCos sincos_of(double x) {
  const SinCos2 both = sincos2(x, x);
  return {both.s[0], both.c[0]};
}

}  // namespace kneewalk
