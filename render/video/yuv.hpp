#pragma once
// RGBA/BGRA to 8-bit YUV 4:2:0 (BT.709, limited range), the encoder's input conversion. Integer
// arithmetic with fixed rounding, so the same pixels give the same bytes on every CPU and
// compiler; about 10x faster than swscale's bit-exact path, which the frame rate was bound by.
// Chroma is the mean of each 2x2 block (centre-sited, as swscale's bilinear downsampling).
#include <cstddef>
#include <cstdint>

namespace kneewalk::video {

enum class PixelOrder { RGBA, BGRA };  // byte order of one 4-byte input pixel

struct YuvPlanes {
  std::uint8_t* y;
  std::uint8_t* u;
  std::uint8_t* v;
  int y_stride, u_stride, v_stride;  // bytes between rows
};

// width and height must be even (the encoder checks); the fourth byte of a pixel is ignored.
void to_yuv420(const std::uint8_t* pixels, std::ptrdiff_t stride, int width, int height, PixelOrder order,
               const YuvPlanes& out);

}  // namespace kneewalk::video
