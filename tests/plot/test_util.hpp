#pragma once
// Helpers for the plot tests: decoded PNG pixels and scratch directories.
#include <cairo.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "temp_dir.hpp"

namespace kneewalk::plot::testing {

struct Rgb {
  int r = 0, g = 0, b = 0;
  int darkness() const { return 255 * 3 - r - g - b; }
  bool operator==(const Rgb&) const = default;
};

// A decoded PNG, pixels as opaque RGB.
class Pixels {
 public:
  explicit Pixels(const std::string& png) {
    struct Reader {
      const std::string* data;
      std::size_t at = 0;
    } reader{&png};
    cairo_surface_t* s = cairo_image_surface_create_from_png_stream(
        [](void* closure, unsigned char* out, unsigned int n) {
          auto* r = static_cast<Reader*>(closure);
          if (r->data->size() - r->at < n) return CAIRO_STATUS_READ_ERROR;
          r->data->copy(reinterpret_cast<char*>(out), n, r->at);
          r->at += n;
          return CAIRO_STATUS_SUCCESS;
        },
        &reader);
    status_ = cairo_surface_status(s);
    if (status_ == CAIRO_STATUS_SUCCESS) {
      w_ = cairo_image_surface_get_width(s);
      h_ = cairo_image_surface_get_height(s);
      const int stride = cairo_image_surface_get_stride(s);
      const unsigned char* data = cairo_image_surface_get_data(s);
      for (int y = 0; y < h_; ++y)
        for (int x = 0; x < w_; ++x) px_.push_back(reinterpret_cast<const std::uint32_t*>(data + y * stride)[x]);
    }
    cairo_surface_destroy(s);
  }
  bool ok() const { return status_ == CAIRO_STATUS_SUCCESS; }
  int width() const { return w_; }
  int height() const { return h_; }
  Rgb at(int x, int y) const {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) throw std::out_of_range("pixel outside the image");
    const std::uint32_t p = px_[static_cast<std::size_t>(y) * w_ + x];
    return {static_cast<int>((p >> 16) & 0xff), static_cast<int>((p >> 8) & 0xff), static_cast<int>(p & 0xff)};
  }
  // Darkest pixel within `radius` pixels of (x, y): tolerant to antialiasing.
  int darkness_near(double x, double y, int radius = 1) const {
    int best = 0;
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx)
        best = std::max(best, at(static_cast<int>(x) + dx, static_cast<int>(y) + dy).darkness());
    return best;
  }

 private:
  cairo_status_t status_ = CAIRO_STATUS_NULL_POINTER;
  int w_ = 0, h_ = 0;
  std::vector<std::uint32_t> px_;
};

// Figure points -> PNG pixel coordinates.
inline Point to_pixels(const Figure& f, Point pt) { return {pt.x * f.dpi() / 72.0, pt.y * f.dpi() / 72.0}; }

using kneewalk::test_support::TempDir;  // scratch directories (tests/support/temp_dir.hpp)

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace kneewalk::plot::testing
