// Ticks and axis labels: which values each axis marks, how much room the tick labels, axis
// labels, the multiplier and the title take round the plotting area, and where they are drawn.
// An automatic axis gets the densest nice set (ticks.hpp) whose labels keep a gap, so a narrow
// panel thins its ticks instead of overprinting them; end labels are centred on their ticks and
// the insets let them stick out past the frame rather than shift them off their values.
#include <algorithm>
#include <numbers>

#include "plot/axes.hpp"
#include "plot/axes_internal.hpp"
#include "plot/cairo_util.hpp"
#include "plot/text.hpp"
#include "plot/ticks.hpp"

namespace kneewalk::plot {
namespace detail {

std::vector<double> pick_ticks(const std::optional<std::vector<double>>& manual, Interval r, double length,
                               bool horizontal, const TextRenderer& text, const TextFont& font, TickLabels& labels) {
  std::vector<double> ticks;
  if (manual) {
    const double tol = 1e-9 * r.span();
    for (double v : *manual)
      if (v >= r.lo - tol && v <= r.hi + tol) ticks.push_back(v);
    labels = format_ticks(ticks);
    return ticks;
  }
  const double em = font.size;
  int n = std::clamp(static_cast<int>(length / (horizontal ? 4.5 * em : 2.5 * em)) + 1, 2, 10);
  for (;;) {
    ticks = nice_ticks(r.lo, r.hi, n);
    labels = format_ticks(ticks);
    if (ticks.size() < 2 || n <= 2) return ticks;
    double need = 0.0;
    for (const std::string& l : labels.text) {
      const TextSize s = text.measure(l, font);
      need = std::max(need, horizontal ? s.w : s.h);
    }
    need += horizontal ? em : 0.3 * em;
    if ((ticks[1] - ticks[0]) * length / r.span() >= need) return ticks;
    n = static_cast<int>(ticks.size()) - 1;
  }
}

}  // namespace detail

namespace {

using detail::TextFont;
using detail::TextSize;

TextSize max_size(const std::vector<std::string>& labels, const detail::TextRenderer& text, const TextFont& font) {
  TextSize m;
  for (const std::string& l : labels) {
    const TextSize s = text.measure(l, font);
    m.w = std::max(m.w, s.w);
    m.h = std::max(m.h, s.h);
  }
  return m;
}

}  // namespace

Axes::Insets Axes::insets(const Scale& sc, const detail::TextRenderer& text, const Theme& theme) const {
  const Transform& t = sc.transform;
  const TextFont tick_font{theme.font_family, theme.tick_font_size};
  const TextFont label_font{theme.font_family, theme.font_size};
  Insets in;
  if (y_.visible) {
    const TextSize m = max_size(sc.ylabels, text, tick_font);
    in.left = theme.tick_length + theme.pad + m.w;
    if (!y_.label.empty()) in.left += theme.pad + text.measure(y_.label, label_font).h;
    if (!sc.ymultiplier.empty()) in.top = text.measure(sc.ymultiplier, tick_font).h + theme.pad;
    // End labels are centred on their ticks and may stick out past the frame.
    if (!sc.yticks.empty()) {
      in.top = std::max(in.top, m.h / 2 - (t.ylim().hi - sc.yticks.back()) * t.scale_y());
      in.bottom = std::max(in.bottom, m.h / 2 - (sc.yticks.front() - t.ylim().lo) * t.scale_y());
    }
  }
  if (x_.visible) {
    const TextSize m = max_size(sc.xlabels, text, tick_font);
    double bottom = theme.tick_length + theme.pad + m.h;
    const double label_h = x_.label.empty() ? 0.0 : text.measure(x_.label, label_font).h;
    const double mult_h = sc.xmultiplier.empty() ? 0.0 : text.measure(sc.xmultiplier, tick_font).h;
    if (label_h > 0 || mult_h > 0) bottom += theme.pad + std::max(label_h, mult_h);
    in.bottom = std::max(in.bottom, bottom);
    if (!sc.xticks.empty()) {
      const double first = text.measure(sc.xlabels.front(), tick_font).w / 2;
      const double last = text.measure(sc.xlabels.back(), tick_font).w / 2;
      in.left = std::max(in.left, first - (sc.xticks.front() - t.xlim().lo) * t.scale_x());
      in.right = std::max(in.right, last - (t.xlim().hi - sc.xticks.back()) * t.scale_x());
    }
  }
  if (!title_.empty()) in.top = std::max(in.top, text.measure(title_, label_font).h + theme.pad);
  if (sc.legend_outside) in.right += legend_size(text, theme).first + 0.5 * theme.font_size;
  // Half of the frame line lies outside the plotting area.
  const double half = 0.5 * theme.frame_width;
  in.left += half;
  in.right += half;
  in.top += half;
  in.bottom += half;
  return in;
}

void Axes::draw_axes(cairo_t* cr, const Scale& sc, const detail::TextRenderer& text, const Theme& theme) const {
  const Transform& t = sc.transform;
  const Rect& a = t.area();
  const TextFont tick_font{theme.font_family, theme.tick_font_size};
  const TextFont label_font{theme.font_family, theme.font_size};
  detail::set_color(cr, theme.frame_color);

  detail::set_line(cr, LineStyle::Solid, theme.frame_width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  if (frame_ == Frame::Box) {
    cairo_rectangle(cr, a.x, a.y, a.w, a.h);
  } else if (frame_ == Frame::Open) {
    // A spine only where its axis shows: a stick diagram keeps just the x axis.
    cairo_move_to(cr, a.x, y_.visible ? a.y : a.bottom());
    cairo_line_to(cr, a.x, a.bottom());
    if (x_.visible) cairo_line_to(cr, a.right(), a.bottom());
  }
  cairo_stroke(cr);

  detail::set_line(cr, LineStyle::Solid, theme.tick_width);
  const double gap = theme.tick_length + theme.pad;
  if (x_.visible) {
    for (double v : sc.xticks) {
      cairo_move_to(cr, t.to_x(v), a.bottom());
      cairo_rel_line_to(cr, 0, theme.tick_length);
    }
    cairo_stroke(cr);
    for (std::size_t i = 0; i < sc.xticks.size(); ++i)
      text.draw(sc.xlabels[i], tick_font, {t.to_x(sc.xticks[i]), a.bottom() + gap}, Anchor::Top, theme.frame_color);
    const double below = a.bottom() + gap + max_size(sc.xlabels, text, tick_font).h + theme.pad;
    if (!x_.label.empty()) text.draw(x_.label, label_font, {a.x + a.w / 2, below}, Anchor::Top, theme.frame_color);
    // On the axis label's line, at the right end, as journals place it.
    if (!sc.xmultiplier.empty())
      text.draw(sc.xmultiplier, tick_font, {a.right(), below}, Anchor::TopRight, theme.frame_color);
  }
  if (y_.visible) {
    for (double v : sc.yticks) {
      cairo_move_to(cr, a.x, t.to_y(v));
      cairo_rel_line_to(cr, -theme.tick_length, 0);
    }
    cairo_stroke(cr);
    for (std::size_t i = 0; i < sc.yticks.size(); ++i)
      text.draw(sc.ylabels[i], tick_font, {a.x - gap, t.to_y(sc.yticks[i])}, Anchor::Right, theme.frame_color);
    if (!y_.label.empty()) {
      const double w = max_size(sc.ylabels, text, tick_font).w;
      // Rotated a quarter turn: the text's bottom edge faces the axis.
      text.draw(y_.label, label_font, {a.x - gap - w - theme.pad, a.y + a.h / 2}, Anchor::Bottom, theme.frame_color,
                std::numbers::pi / 2);
    }
    if (!sc.ymultiplier.empty())
      text.draw(sc.ymultiplier, tick_font, {a.x, a.y - theme.pad}, Anchor::BottomLeft, theme.frame_color);
  }
  if (!title_.empty())
    text.draw(title_, label_font, {a.x + a.w / 2, a.y - theme.pad}, Anchor::Bottom, theme.frame_color);
}

}  // namespace kneewalk::plot
