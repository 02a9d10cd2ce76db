#include "yuv.hpp"

#include <cmath>

namespace kneewalk::video {
namespace {

// BT.709 luma weights; limited range puts Y in [16, 235] and U, V in [16, 240].
constexpr double kKr = 0.2126, kKb = 0.0722, kKg = 1.0 - kKr - kKb;
constexpr int kShift = 16;  // fixed-point fraction bits of the coefficients
constexpr int fixed(double c) { return int(c * (1 << kShift) + (c < 0 ? -0.5 : 0.5)); }
constexpr double kYScale = 219.0 / 255.0, kCScale = 224.0 / 255.0;
constexpr int kYr = fixed(kYScale * kKr), kYg = fixed(kYScale * kKg), kYb = fixed(kYScale * kKb);
constexpr int kUr = fixed(-kCScale * kKr / (2 * (1 - kKb))), kUg = fixed(-kCScale * kKg / (2 * (1 - kKb)));
constexpr int kUb = fixed(kCScale * 0.5);
constexpr int kVr = kUb, kVg = fixed(-kCScale * kKg / (2 * (1 - kKr)));
constexpr int kVb = fixed(-kCScale * kKb / (2 * (1 - kKr)));

template <PixelOrder Order>
void convert(const std::uint8_t* pixels, std::ptrdiff_t stride, int width, int height, const YuvPlanes& out) {
  constexpr int R = Order == PixelOrder::RGBA ? 0 : 2, G = 1, B = 2 - R;
  for (int y = 0; y < height; y += 2) {
    const std::uint8_t* row0 = pixels + std::ptrdiff_t(y) * stride;
    const std::uint8_t* row1 = row0 + stride;
    std::uint8_t* y0 = out.y + std::ptrdiff_t(y) * out.y_stride;
    std::uint8_t* y1 = y0 + out.y_stride;
    std::uint8_t* u = out.u + std::ptrdiff_t(y / 2) * out.u_stride;
    std::uint8_t* v = out.v + std::ptrdiff_t(y / 2) * out.v_stride;
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = row0 + 4 * x;
      const std::uint8_t* q = row1 + 4 * x;
      y0[x] = std::uint8_t(16 + ((kYr * p[R] + kYg * p[G] + kYb * p[B] + (1 << (kShift - 1))) >> kShift));
      y1[x] = std::uint8_t(16 + ((kYr * q[R] + kYg * q[G] + kYb * q[B] + (1 << (kShift - 1))) >> kShift));
    }
    for (int x = 0; x < width / 2; ++x) {
      const std::uint8_t* p = row0 + 8 * x;
      const std::uint8_t* q = row1 + 8 * x;
      const int r = p[R] + p[4 + R] + q[R] + q[4 + R];  // sums of four: the shift below also averages
      const int g = p[G] + p[4 + G] + q[G] + q[4 + G];
      const int b = p[B] + p[4 + B] + q[B] + q[4 + B];
      // >> of a negative sum floors (C++20), so + half rounds half up on either side of zero.
      constexpr int kHalf = 1 << (kShift + 1);
      u[x] = std::uint8_t(128 + ((kUr * r + kUg * g + kUb * b + kHalf) >> (kShift + 2)));
      v[x] = std::uint8_t(128 + ((kVr * r + kVg * g + kVb * b + kHalf) >> (kShift + 2)));
    }
  }
}

}  // namespace

void to_yuv420(const std::uint8_t* pixels, std::ptrdiff_t stride, int width, int height, PixelOrder order,
               const YuvPlanes& out) {
  if (order == PixelOrder::RGBA)
    convert<PixelOrder::RGBA>(pixels, stride, width, height, out);
  else
    convert<PixelOrder::BGRA>(pixels, stride, width, height, out);
}

}  // namespace kneewalk::video
