#pragma once
// Internal to Axes (not part of the public API): what its parts share. axes.cpp keeps the
// Axes object and the drawing order; axes_artists.cpp the artists; axes_ticks.cpp the ticks,
// axis labels and the room they take; axes_labels.cpp where text labels go; axes_legend.cpp
// where the legend goes and how it looks.
#include <cairo.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plot/axes.hpp"
#include "plot/text.hpp"
#include "plot/ticks.hpp"

namespace kneewalk::plot::detail {

struct LegendEntry {
  std::string label;
  std::optional<SeriesStyle> series;  // line and/or marker sample
  std::optional<FillStyle> fill;      // patch sample
};

struct DrawContext {
  cairo_t* cr;
  const Transform& t;
  const TextRenderer& text;
  const Theme& theme;
  std::optional<Rect> label{};  // where the arrangement put this artist's label
};

// A label an artist asks to place: its point [pt] and how it may move.
struct LabelRequest {
  Point at;     // the anchor point, offset applied
  Point point;  // the point itself, before any offset
  std::string markup;
  TextStyle style;
};

class Artist {
 public:
  virtual ~Artist() = default;
  // Data extent along one axis, for autoscaling; none: does not take part.
  virtual std::optional<Interval> extent(bool /*x_axis*/) const { return std::nullopt; }
  // Rasters define their own extent exactly; other extents get the axes' margin.
  virtual bool padded() const { return true; }
  virtual bool clipped() const { return true; }
  virtual std::optional<LegendEntry> legend() const { return std::nullopt; }
  // The data samples it draws [pt] with their half size, for legend placement.
  virtual void samples(const Transform& /*t*/, std::vector<Point>& /*at*/, std::vector<double>& /*radius*/) const {}
  // The line pieces it strokes [pt], for legend and label placement.
  virtual void lines(const Transform& /*t*/, std::vector<Segment>& /*out*/) const {}
  virtual std::optional<LabelRequest> label(const Transform& /*t*/) const { return std::nullopt; }
  virtual void draw(const DrawContext& dc) const = 0;
};

// Limits and markup are checked where they are set, so a mistake fails at its call.
Interval checked_range(double lo, double hi, const char* what);
std::string checked_markup(std::string markup);

// The font of a text or annotation label: the theme's unless the style names a size or weight.
TextFont label_font(const Theme& theme, const TextStyle& s);

// Fills the current path in a fill style, then outlines it: a polygon and its legend patch.
void paint_fill(cairo_t* cr, const FillStyle& s);

// Ticks for one axis over range `r`, `length` points long: the manual ones inside the range,
// or else the densest nice set whose labels do not collide. `labels` gets their text.
std::vector<double> pick_ticks(const std::optional<std::vector<double>>& manual, Interval r, double length,
                               bool horizontal, const TextRenderer& text, const TextFont& font, TickLabels& labels);

// The box of every artist's label, in the order added (none for an artist without one); those
// that avoid keep clear of `lines`, of the earlier labels and of the plotting area's edge.
std::vector<std::optional<Rect>> place_labels(const std::vector<std::unique_ptr<Artist>>& artists, const Transform& t,
                                              const std::vector<Segment>& lines, const TextRenderer& text,
                                              const Theme& theme);

}  // namespace kneewalk::plot::detail
