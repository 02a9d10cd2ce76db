// The legend: its size, where it goes and how it looks. LegendLoc::Best takes the inside place
// covering the fewest data samples, drawn lines and labels, trying matplotlib's nine places
// first and then a grid of tenths of the free room, since a gap between curves is as good as a
// corner; when every inside place covers something, the legend goes outside, right of the
// plotting area, which narrows to make room (Figure asks legend_outside of every scale it
// tries).
#include <algorithm>
#include <limits>

#include "plot/axes.hpp"
#include "plot/axes_internal.hpp"
#include "plot/cairo_util.hpp"
#include "plot/text.hpp"

namespace kneewalk::plot {
namespace {

using detail::LegendEntry;
using detail::TextFont;
using detail::TextSize;

// Width of a legend's samples [pt]: long enough for a full dash-dot period when a line is shown,
// a marker's room when only markers and patches are.
double legend_sample(bool lines, double em) { return lines ? 2.5 * em : 1.5 * em; }

// Legend places tried by LegendLoc::Best, in matplotlib's order: (x, y) fractions of the free room.
constexpr Point kLegendPlaces[9] = {{1, 0}, {0, 0}, {0, 1}, {1, 1}, {1, 0.5}, {0, 0.5}, {0.5, 1}, {0.5, 0}, {0.5, 0.5}};

Point pinned_place(LegendLoc loc) {
  switch (loc) {
    case LegendLoc::UpperLeft: return {0, 0};
    case LegendLoc::LowerLeft: return {0, 1};
    case LegendLoc::LowerRight: return {1, 1};
    default: return {1, 0};
  }
}

}  // namespace

void Axes::place_legend(const Scale& sc, const detail::TextRenderer& text, const Theme& theme, Arranged& out) const {
  if (!legend_) return;
  const Transform& t = sc.transform;
  const Rect& area = t.area();
  std::vector<Rect> labels;
  for (const auto& box : out.label_box)
    if (box) labels.push_back(*box);
  const auto [w, h] = legend_size(text, theme);
  if (w <= 0) return;
  const double inset = 0.5 * theme.font_size;
  auto box_at = [&](Point f) {
    return Rect{area.x + inset + f.x * (area.w - 2 * inset - w), area.y + inset + f.y * (area.h - 2 * inset - h), w, h};
  };
  auto badness = [&](const Rect& box) {
    int bad = 0;
    for (std::size_t k = 0; k < out.samples.size(); ++k)
      bad += inside(out.samples[k], inflated(box, out.sample_radius[k] + 1.0));
    for (const Segment& s : out.lines) bad += crosses(s, box);
    for (const Rect& l : labels) bad += l.overlaps(box);
    return bad;
  };
  if (sc.legend_outside) {
    out.legend = Rect{area.right() + inset, area.y, w, h};
  } else if (*legend_ == LegendLoc::Best) {
    // matplotlib's nine places first; then, before giving up on the inside, every place on a
    // grid of tenths of the free room (a gap between curves is as good as a corner).
    std::vector<Point> places(std::begin(kLegendPlaces), std::end(kLegendPlaces));
    for (int j = 0; j <= 10; ++j)
      for (int i = 10; i >= 0; --i) places.push_back({i / 10.0, j / 10.0});
    out.legend_badness = std::numeric_limits<int>::max();
    for (const Point& f : places) {
      const Rect box = box_at(f);
      const int bad = badness(box);
      if (bad < out.legend_badness) out.legend_badness = bad, out.legend = box;
      if (bad == 0) break;
    }
  } else {
    out.legend = box_at(pinned_place(*legend_));
  }
}

bool Axes::legend_outside(const Scale& sc, const detail::TextRenderer& text, const Theme& theme) const {
  if (!legend_ || legend_size(text, theme).first <= 0) return false;
  if (*legend_ == LegendLoc::Outside) return true;
  if (*legend_ != LegendLoc::Best) return false;
  Scale inside_scale = sc;
  inside_scale.legend_outside = false;
  return arrange(inside_scale, text, theme).legend_badness > 0;
}

std::pair<double, double> Axes::legend_size(const detail::TextRenderer& text, const Theme& theme) const {
  const TextFont font{theme.font_family, theme.font_size};
  const double em = theme.font_size;
  const double pad = 0.4 * em;
  double text_w = 0.0, h = 2 * pad;
  bool any = false, lines = false;
  for (const auto& a : artists_) {
    const auto e = a->legend();
    if (!e) continue;
    any = true;
    lines = lines || (e->series && e->series->line != LineStyle::None);
    const TextSize s = text.measure(e->label, font);
    const double marker = e->series && e->series->marker != Marker::None ? e->series->marker_size + 1.0 : 0.0;
    h += std::max(s.h, marker);
    text_w = std::max(text_w, s.w);
  }
  if (!any) return {0.0, 0.0};
  return {pad + legend_sample(lines, em) + 0.5 * em + text_w + pad, h};
}

void Axes::draw_legend(cairo_t* cr, const Rect& box, const detail::TextRenderer& text, const Theme& theme) const {
  std::vector<LegendEntry> entries;
  for (const auto& a : artists_)
    if (auto e = a->legend()) entries.push_back(std::move(*e));
  if (entries.empty()) return;

  const TextFont font{theme.font_family, theme.font_size};
  const double em = theme.font_size;
  bool lines = false;
  for (const LegendEntry& e : entries) lines = lines || (e.series && e.series->line != LineStyle::None);
  const double sample = legend_sample(lines, em);
  const double gap = 0.5 * em;
  const double pad = 0.4 * em;
  std::vector<double> heights;
  for (const LegendEntry& e : entries) {
    const TextSize s = text.measure(e.label, font);
    const double marker = e.series && e.series->marker != Marker::None ? e.series->marker_size + 1.0 : 0.0;
    heights.push_back(std::max(s.h, marker));
  }
  const double x = box.x, y = box.y;

  cairo_rectangle(cr, x, y, box.w, box.h);
  detail::set_color(cr, palette::white.with_alpha(0.85));
  cairo_fill_preserve(cr);
  detail::set_line(cr, LineStyle::Solid, 0.4);
  detail::set_color(cr, palette::grey);
  cairo_stroke(cr);

  double row_top = y + pad;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double yc = row_top + heights[i] / 2;
    const double x0 = x + pad;
    if (e.series) {
      const SeriesStyle& s = *e.series;
      if (s.line != LineStyle::None) {
        cairo_move_to(cr, x0, yc);
        cairo_line_to(cr, x0 + sample, yc);
        detail::set_line(cr, s.line, s.width);
        detail::set_color(cr, *s.color);
        cairo_stroke(cr);
      }
      detail::draw_marker(cr, s.marker, {x0 + sample / 2, yc}, s.marker_size, *s.color, s.marker_filled);
    } else if (e.fill) {
      cairo_rectangle(cr, x0, yc - 0.35 * em, sample, 0.7 * em);
      detail::paint_fill(cr, *e.fill);
    }
    text.draw(e.label, font, {x0 + sample + gap, yc}, Anchor::Left, theme.frame_color);
    row_top += heights[i];
  }
}

}  // namespace kneewalk::plot
