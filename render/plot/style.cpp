#include "plot/style.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "plot/cairo_util.hpp"

namespace kneewalk::plot {

std::vector<double> dash_pattern(LineStyle style, double width_pt) {
  const double s = std::max(width_pt, 1.0);
  switch (style) {
    case LineStyle::Dashed: return {3.7 * s, 1.6 * s};
    case LineStyle::DashDot: return {6.4 * s, 1.6 * s, 1.0 * s, 1.6 * s};
    case LineStyle::Dotted: return {0.0, 2.0 * s};
    case LineStyle::Solid:
    case LineStyle::None: break;
  }
  return {};
}

namespace detail {

void set_color(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void set_line(cairo_t* cr, LineStyle style, double width_pt) {
  const std::vector<double> dashes = dash_pattern(style, width_pt);
  cairo_set_line_width(cr, width_pt);
  cairo_set_dash(cr, dashes.data(), static_cast<int>(dashes.size()), 0.0);
  // Dotted's zero-length dashes only show as dots with round caps.
  cairo_set_line_cap(cr, style == LineStyle::Dotted ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
  // Round joins keep sharp turns in sampled data from growing miter spikes.
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
}

void polyline_path(cairo_t* cr, std::span<const Point> pts) {
  bool pen_down = false;
  for (const Point& p : pts) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      pen_down = false;
      continue;
    }
    if (pen_down) {
      cairo_line_to(cr, p.x, p.y);
    } else {
      cairo_move_to(cr, p.x, p.y);
      pen_down = true;
    }
  }
}

void draw_marker(cairo_t* cr, Marker m, Point c, double size, const Color& color, bool filled) {
  if (m == Marker::None || !std::isfinite(c.x) || !std::isfinite(c.y)) return;
  // Extents chosen so the four shapes look about equally heavy at one size.
  const double r = size / 2.0;
  cairo_new_path(cr);
  switch (m) {
    case Marker::Circle: cairo_arc(cr, c.x, c.y, r, 0.0, 2.0 * std::numbers::pi); break;
    case Marker::Square: cairo_rectangle(cr, c.x - 0.9 * r, c.y - 0.9 * r, 1.8 * r, 1.8 * r); break;
    case Marker::Diamond:
      cairo_move_to(cr, c.x, c.y - 1.25 * r);
      cairo_line_to(cr, c.x + 1.25 * r, c.y);
      cairo_line_to(cr, c.x, c.y + 1.25 * r);
      cairo_line_to(cr, c.x - 1.25 * r, c.y);
      cairo_close_path(cr);
      break;
    case Marker::Triangle: {
      // Centroid on the data point, apex up.
      const double R = 1.25 * r;
      cairo_move_to(cr, c.x, c.y - R);
      cairo_line_to(cr, c.x + R * std::sqrt(3.0) / 2.0, c.y + R / 2.0);
      cairo_line_to(cr, c.x - R * std::sqrt(3.0) / 2.0, c.y + R / 2.0);
      cairo_close_path(cr);
      break;
    }
    case Marker::None: break;
  }
  set_color(cr, color);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_set_line_width(cr, std::max(0.5, size / 6.0));
  if (filled) cairo_fill_preserve(cr);
  cairo_stroke(cr);
}

}  // namespace detail
}  // namespace kneewalk::plot
