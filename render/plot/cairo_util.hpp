#pragma once
// Internal Cairo helpers shared by the artists (not part of the public API).
#include <cairo.h>

#include <memory>
#include <span>

#include "plot/style.hpp"

namespace kneewalk::plot::detail {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

void set_color(cairo_t* cr, const Color& c);
// Line width, dashes, caps and joins for a stroke in `style`.
void set_line(cairo_t* cr, LineStyle style, double width_pt);
// Appends a polyline, starting a new sub-path after every non-finite point so
// NaN leaves a gap instead of a jump.
void polyline_path(cairo_t* cr, std::span<const Point> pts);
// One marker centred at `c`, filled and/or stroked immediately.
void draw_marker(cairo_t* cr, Marker m, Point c, double size, const Color& color, bool filled);

}  // namespace kneewalk::plot::detail
