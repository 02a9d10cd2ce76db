#include "plot/image_compare.hpp"

#include <cairo.h>

#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "plot/cairo_util.hpp"
#include "plot/output.hpp"

namespace kneewalk::plot {
namespace {

using detail::SurfacePtr;

// Loads a PNG as ARGB32 whatever its PNG colour type, so pixels read uniformly.
SurfacePtr load_argb(const std::string& path) {
  SurfacePtr png(cairo_image_surface_create_from_png(path.c_str()));
  if (const cairo_status_t st = cairo_surface_status(png.get()); st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("compare_png: cannot read '" + path + "': " + cairo_status_to_string(st));
  if (cairo_image_surface_get_format(png.get()) == CAIRO_FORMAT_ARGB32) return png;
  const int w = cairo_image_surface_get_width(png.get());
  const int h = cairo_image_surface_get_height(png.get());
  SurfacePtr argb(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
  detail::ContextPtr cr(cairo_create(argb.get()));
  cairo_set_source_surface(cr.get(), png.get(), 0, 0);
  cairo_set_operator(cr.get(), CAIRO_OPERATOR_SOURCE);
  cairo_paint(cr.get());
  cairo_surface_flush(argb.get());
  return argb;
}

std::uint32_t* row(cairo_surface_t* s, int y) {
  return reinterpret_cast<std::uint32_t*>(cairo_image_surface_get_data(s) +
                                          static_cast<std::ptrdiff_t>(y) * cairo_image_surface_get_stride(s));
}

}  // namespace

ImageDiff compare_png(const std::string& a, const std::string& b, int channel_threshold, const std::string& diff_out) {
  const SurfacePtr sa = load_argb(a);
  const SurfacePtr sb = load_argb(b);
  ImageDiff d;
  d.width = cairo_image_surface_get_width(sa.get());
  d.height = cairo_image_surface_get_height(sa.get());
  d.width_b = cairo_image_surface_get_width(sb.get());
  d.height_b = cairo_image_surface_get_height(sb.get());
  d.same_size = d.width == d.width_b && d.height == d.height_b;
  if (!d.same_size) return d;

  SurfacePtr diff;
  if (!diff_out.empty()) {
    diff.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, d.width, d.height));
    cairo_surface_flush(diff.get());
  }
  double sum = 0.0;
  for (int y = 0; y < d.height; ++y) {
    const std::uint32_t* ra = row(sa.get(), y);
    const std::uint32_t* rb = row(sb.get(), y);
    std::uint32_t* rd = diff ? row(diff.get(), y) : nullptr;
    for (int x = 0; x < d.width; ++x) {
      int worst = 0;
      for (int shift = 0; shift < 32; shift += 8) {
        const int delta =
            std::abs(static_cast<int>((ra[x] >> shift) & 0xff) - static_cast<int>((rb[x] >> shift) & 0xff));
        sum += delta;
        if (delta > worst) worst = delta;
      }
      const bool differs = worst > channel_threshold;
      d.differing_pixels += differs;
      if (!rd) continue;
      if (differs) {
        rd[x] = 0xffff0000u;
      } else {
        // Luminance of a over white, faded so the red stands out.
        const std::uint32_t p = ra[x];
        const double alpha = ((p >> 24) & 0xff) / 255.0;
        const double lum = 0.299 * ((p >> 16) & 0xff) + 0.587 * ((p >> 8) & 0xff) + 0.114 * (p & 0xff);
        const double over_white = lum + 255.0 * (1.0 - alpha);
        const auto v = static_cast<std::uint32_t>(0.25 * over_white + 0.75 * 255.0);
        rd[x] = 0xff000000u | (v << 16) | (v << 8) | v;
      }
    }
  }
  const double pixels = static_cast<double>(d.width) * d.height;
  d.differing_fraction = pixels > 0 ? d.differing_pixels / pixels : 0.0;
  d.mean_abs_diff = pixels > 0 ? sum / (4.0 * pixels) : 0.0;
  if (diff) {
    cairo_surface_mark_dirty(diff.get());
    io::write_file_atomic(diff_out, detail::encode_png(diff.get()));
  }
  return d;
}

}  // namespace kneewalk::plot
