// The Axes object: its settings, its artists in the order added, the limits and ticks resolved
// for a plotting area, and the drawing order: grid, artists (clipped to the area unless they
// are labels), frame, ticks and axis labels, legend. Where the labels and the legend go is
// arranged once per scale from what the artists take up. The parts live beside it:
// axes_artists.cpp, axes_ticks.cpp, axes_labels.cpp, axes_legend.cpp (axes_internal.hpp).
#include "plot/axes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plot/axes_internal.hpp"
#include "plot/cairo_util.hpp"
#include "plot/text.hpp"
#include "plot/ticks.hpp"

namespace kneewalk::plot {
namespace detail {

Interval checked_range(double lo, double hi, const char* what) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    throw std::invalid_argument(std::string("kneewalk::plot: ") + what + " needs finite lo < hi");
  return {lo, hi};
}

std::string checked_markup(std::string markup) {
  detail::check_markup(markup);
  return markup;
}

}  // namespace detail

namespace {

using detail::Artist;
using detail::TextFont;

std::optional<Interval> merge(std::optional<Interval> a, std::optional<Interval> b) {
  if (!a) return b;
  if (!b) return a;
  return Interval{std::min(a->lo, b->lo), std::max(a->hi, b->hi)};
}

// The part of a segment inside a rectangle, if any.
std::optional<Segment> clip(const Segment& s, const Rect& r) {
  const auto t = clip_interval(s, r, false);
  if (!t) return std::nullopt;
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  return Segment{{s.a.x + t->first * dx, s.a.y + t->first * dy}, {s.a.x + t->second * dx, s.a.y + t->second * dy}};
}

bool within(const Point& p, const Rect& r) { return p.x >= r.x && p.x <= r.right() && p.y >= r.y && p.y <= r.bottom(); }

}  // namespace

Axes::Axes() = default;
Axes::~Axes() = default;

Axes& Axes::set_xlim(double lo, double hi) {
  x_.limits = detail::checked_range(lo, hi, "set_xlim");
  return *this;
}
Axes& Axes::set_ylim(double lo, double hi) {
  y_.limits = detail::checked_range(lo, hi, "set_ylim");
  return *this;
}
Axes& Axes::set_margin(double fraction) {
  if (!(fraction >= 0.0 && fraction < 1.0))
    throw std::invalid_argument("kneewalk::plot: set_margin needs 0 <= fraction < 1");
  margin_ = fraction;
  return *this;
}
Axes& Axes::set_xlabel(std::string markup) {
  x_.label = detail::checked_markup(std::move(markup));
  return *this;
}
Axes& Axes::set_ylabel(std::string markup) {
  y_.label = detail::checked_markup(std::move(markup));
  return *this;
}
Axes& Axes::set_title(std::string markup) {
  title_ = detail::checked_markup(std::move(markup));
  return *this;
}
Axes& Axes::set_caption(std::string markup) {
  caption_ = detail::checked_markup(std::move(markup));
  return *this;
}
Axes& Axes::set_xticks(std::vector<double> ticks) {
  x_.ticks = std::move(ticks);
  return *this;
}
Axes& Axes::set_yticks(std::vector<double> ticks) {
  y_.ticks = std::move(ticks);
  return *this;
}
Axes& Axes::show_xaxis(bool on) {
  x_.visible = on;
  return *this;
}
Axes& Axes::show_yaxis(bool on) {
  y_.visible = on;
  return *this;
}
Axes& Axes::set_grid(bool on) {
  grid_ = on;
  return *this;
}
Axes& Axes::set_frame(Frame frame) {
  frame_ = frame;
  return *this;
}
Axes& Axes::set_equal_aspect(bool on, Anchor anchor) {
  equal_aspect_ = on;
  aspect_anchor_ = anchor;
  return *this;
}
Axes& Axes::legend(LegendLoc loc) {
  legend_ = loc;
  return *this;
}

Color Axes::next_color() { return palette::cycle[colors_used_++ % palette::cycle.size()]; }

void Axes::add(std::unique_ptr<Artist> artist) { artists_.push_back(std::move(artist)); }

Interval Axes::auto_range(bool x_axis) const {
  std::optional<Interval> padded, tight;
  for (const auto& a : artists_) {
    std::optional<Interval>& into = a->padded() ? padded : tight;
    into = merge(into, a->extent(x_axis));
  }
  if (!padded && !tight) return {0.0, 1.0};
  if (padded) {
    const double span = padded->span();
    // A single value gets a window around it instead of a zero-width axis.
    const double pad = span > 0 ? margin_ * span : (padded->lo != 0 ? 0.05 * std::abs(padded->lo) : 0.5);
    padded = Interval{padded->lo - pad, padded->hi + pad};
  }
  return *merge(padded, tight);
}

Axes::Scale Axes::resolve(const Rect& area, const detail::TextRenderer& text, const Theme& theme) const {
  Interval xr = x_.limits.value_or(auto_range(true));
  Interval yr = y_.limits.value_or(auto_range(false));
  if (equal_aspect_ && area.w > 0 && area.h > 0) {
    const double s = std::min(area.w / xr.span(), area.h / yr.span());  // pt per data unit
    // keep < 0: the lower limit stays; > 0: the upper; 0: centred.
    auto grow = [](Interval r, double span, int keep) {
      if (keep < 0) return Interval{r.lo, r.lo + span};
      if (keep > 0) return Interval{r.hi - span, r.hi};
      const double c = 0.5 * (r.lo + r.hi);
      return Interval{c - 0.5 * span, c + 0.5 * span};
    };
    const Anchor a = aspect_anchor_;
    const int keep_x = (a == Anchor::TopLeft || a == Anchor::Left || a == Anchor::BottomLeft)      ? -1
                       : (a == Anchor::TopRight || a == Anchor::Right || a == Anchor::BottomRight) ? 1
                                                                                                   : 0;
    const int keep_y = (a == Anchor::BottomLeft || a == Anchor::Bottom || a == Anchor::BottomRight) ? -1
                       : (a == Anchor::TopLeft || a == Anchor::Top || a == Anchor::TopRight)        ? 1
                                                                                                    : 0;
    xr = grow(xr, area.w / s, keep_x);
    yr = grow(yr, area.h / s, keep_y);
  }
  Scale sc;
  sc.transform = Transform(area, xr, yr);
  const TextFont font{theme.font_family, theme.tick_font_size};
  TickLabels xl, yl;
  sc.xticks = detail::pick_ticks(x_.ticks, xr, area.w, true, text, font, xl);
  sc.yticks = detail::pick_ticks(y_.ticks, yr, area.h, false, text, font, yl);
  sc.xlabels = std::move(xl.text);
  sc.ylabels = std::move(yl.text);
  sc.xmultiplier = std::move(xl.multiplier);
  sc.ymultiplier = std::move(yl.multiplier);
  return sc;
}

void Axes::draw(cairo_t* cr, const Scale& sc, const detail::TextRenderer& text, const Theme& theme) const {
  const Transform& t = sc.transform;
  const Rect& a = t.area();
  cairo_save(cr);
  if (grid_) {
    cairo_save(cr);
    cairo_rectangle(cr, a.x, a.y, a.w, a.h);
    cairo_clip(cr);
    for (double v : sc.xticks) {
      cairo_move_to(cr, t.to_x(v), a.y);
      cairo_line_to(cr, t.to_x(v), a.bottom());
    }
    for (double v : sc.yticks) {
      cairo_move_to(cr, a.x, t.to_y(v));
      cairo_line_to(cr, a.right(), t.to_y(v));
    }
    detail::set_line(cr, LineStyle::Solid, theme.grid_width);
    detail::set_color(cr, theme.grid_color);
    cairo_stroke(cr);
    cairo_restore(cr);
  }
  const Arranged placed = arrange(sc, text, theme);
  for (std::size_t i = 0; i < artists_.size(); ++i) {
    const auto& artist = artists_[i];
    cairo_save(cr);
    if (artist->clipped()) {
      cairo_rectangle(cr, a.x, a.y, a.w, a.h);
      cairo_clip(cr);
    }
    cairo_new_path(cr);
    artist->draw({cr, t, text, theme, placed.label_box[i]});
    cairo_restore(cr);
  }
  draw_axes(cr, sc, text, theme);
  if (placed.legend) draw_legend(cr, *placed.legend, text, theme);
  cairo_restore(cr);
}

Axes::Arranged Axes::arrange(const Scale& sc, const detail::TextRenderer& text, const Theme& theme) const {
  const Transform& t = sc.transform;
  const Rect& area = t.area();
  Arranged out;
  // What is drawn where it can be seen: clipped artists only inside the plotting area.
  for (const auto& a : artists_) {
    std::vector<Segment> segs;
    a->lines(t, segs);
    for (const Segment& s : segs) {
      if (!a->clipped())
        out.lines.push_back(s);
      else if (const auto c = clip(s, area))
        out.lines.push_back(*c);
    }
    std::vector<Point> pts;
    std::vector<double> radius;
    a->samples(t, pts, radius);
    for (std::size_t k = 0; k < pts.size(); ++k)
      if (!a->clipped() || within(pts[k], area)) {
        out.samples.push_back(pts[k]);
        out.sample_radius.push_back(radius[k]);
      }
  }
  out.label_box = detail::place_labels(artists_, t, out.lines, text, theme);
  place_legend(sc, text, theme, out);
  return out;
}

PanelGeometry Axes::geometry(const Scale& sc, const detail::TextRenderer& text, const Theme& theme) const {
  Arranged a = arrange(sc, text, theme);
  PanelGeometry g{sc.transform.area(), a.legend, std::move(a.samples), std::move(a.lines), {}, {}};
  for (std::size_t i = 0; i < artists_.size(); ++i)
    if (a.label_box[i]) {
      g.labels.push_back(*a.label_box[i]);
      g.label_text.push_back(artists_[i]->label(sc.transform)->markup);
    }
  return g;
}

}  // namespace kneewalk::plot
