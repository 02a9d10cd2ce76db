#pragma once
// One panel's plotting area and what is drawn in it, matplotlib-style.
#include <cairo.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "plot/geometry.hpp"
#include "plot/style.hpp"

namespace kneewalk::plot {

namespace detail {
class Artist;
class TextRenderer;
}  // namespace detail

enum class Frame { Box, Open, None };  // Open: left and bottom spines only
// Best: the inside place covering the fewest data samples and lines (matplotlib's loc="best"),
// or Outside when none is free. Outside: right of the plotting area, which narrows to make room.
enum class LegendLoc { Best, UpperRight, UpperLeft, LowerLeft, LowerRight, Outside };

// A W x H grid of bytes drawn over a data rectangle, one flat cell per byte
// group, never smoothed (basin-of-attraction maps are categorical).
struct Raster {
  int width = 0;
  int height = 0;
  int channels = 3;                  // 3: RGB, 4: RGBA (straight alpha)
  std::vector<std::uint8_t> pixels;  // row-major, width * height * channels
  bool top_row_first = true;         // false: row 0 at the bottom (grids indexed by increasing y)
};

struct DataBox {
  Interval x;
  Interval y;
};

// What one panel drew, in figure points: the plot's own geometry, for tests of placement.
struct PanelGeometry {
  Rect plot;                            // the plotting area
  std::optional<Rect> legend;           // the legend box, when there is one
  std::vector<Point> samples;           // every data sample of its series inside the plotting area
  std::vector<Segment> lines;           // every drawn line piece (series, reference lines, custom obstacles)
  std::vector<Rect> labels;             // the box of every text and annotation label
  std::vector<std::string> label_text;  // their markup, in the same order
};

// Custom content: gets the figure's cairo_t (in points, clipped to the plotting
// area) and the data -> figure transform of this panel.
using DrawFn = std::function<void(cairo_t*, const Transform&)>;
// The line pieces [pt] a custom drawing strokes under a transform.
using LinesFn = std::function<std::vector<Segment>(const Transform&)>;

class Axes {
 public:
  Axes();
  ~Axes();
  Axes(const Axes&) = delete;
  Axes& operator=(const Axes&) = delete;

  // Explicit limits; without them the data's extent plus a margin is used.
  Axes& set_xlim(double lo, double hi);
  Axes& set_ylim(double lo, double hi);
  Axes& set_margin(double fraction);  // of the data span on each side; default 0.05
  // Labels are Pango markup: "θ̇<sub>2</sub> [rad/s]", "<i>u</i><sub>K</sub>".
  // Invalid markup throws std::invalid_argument here.
  Axes& set_xlabel(std::string markup);
  Axes& set_ylabel(std::string markup);
  Axes& set_title(std::string markup);
  // Sub-caption under the panel, shown when the figure uses PanelLabels::Caption.
  Axes& set_caption(std::string markup);
  // Fixed tick positions instead of nice_ticks (those outside the limits are dropped).
  Axes& set_xticks(std::vector<double> ticks);
  Axes& set_yticks(std::vector<double> ticks);
  // Hiding an axis removes its ticks, tick labels and label.
  Axes& show_xaxis(bool on);
  Axes& show_yaxis(bool on);
  Axes& set_grid(bool on = true);
  Axes& set_frame(Frame frame);
  // One data unit is as long in x as in y; the limits grow to fill the area,
  // keeping the side `anchor` names fixed (Bottom: y's lower limit stays, so
  // the ground stays at the bottom of a stick diagram) or else centred.
  Axes& set_equal_aspect(bool on = true, Anchor anchor = Anchor::Center);
  Axes& legend(LegendLoc loc = LegendLoc::Best);

  // Artists, drawn in the order added; those with a label appear in the legend.
  void plot(std::span<const double> x, std::span<const double> y, SeriesStyle style = {});
  // Markers only (a Circle unless the style names a marker).
  void scatter(std::span<const double> x, std::span<const double> y, SeriesStyle style = {});
  void axhline(double y, SeriesStyle style = {});
  void axvline(double x, SeriesStyle style = {});
  void fill_between(std::span<const double> x, std::span<const double> y1, std::span<const double> y2,
                    FillStyle style = {});
  void polygon(std::span<const double> x, std::span<const double> y, FillStyle style = {});
  void image(const Raster& raster, Interval x, Interval y);
  void text(double x, double y, std::string markup, TextStyle style = {});
  // Text at `text_at` with an arrow from its box to `target` (data coordinates).
  void annotate(std::string markup, Point text_at, Point target, TextStyle style = {}, ArrowStyle arrow = {});
  // `extent`, when given, takes part in autoscaling. `lines`, when given, says what the drawing
  // strokes, which legends and avoiding labels keep clear of.
  void custom(DrawFn draw, std::optional<DataBox> extent = {}, LinesFn lines = {});

 private:
  friend class Figure;

  struct AxisState {
    std::optional<Interval> limits;
    std::string label;
    std::optional<std::vector<double>> ticks;
    bool visible = true;
  };
  // Limits and ticks resolved for one plotting area.
  struct Scale {
    Transform transform;
    std::vector<double> xticks, yticks;
    std::vector<std::string> xlabels, ylabels;
    std::string xmultiplier, ymultiplier;  // "×10<sup>5</sup>" shown once per axis, or empty
    bool legend_outside = false;           // LegendLoc::Best found no free place inside
  };
  // Where the legend and the labels went, for one scale.
  struct Arranged {
    std::optional<Rect> legend;
    std::vector<std::optional<Rect>> label_box;  // per artist: its label's box, if it has one
    std::vector<Segment> lines;
    std::vector<Point> samples;
    std::vector<double> sample_radius;  // [pt]: the marker's half size or the line's half width
    int legend_badness = 0;             // Best: samples, lines and labels under the best inside place
  };
  struct Insets {
    double left = 0, right = 0, top = 0, bottom = 0;
  };

  Color next_color();
  void add(std::unique_ptr<detail::Artist> artist);
  Interval auto_range(bool x_axis) const;
  Scale resolve(const Rect& area, const detail::TextRenderer& text, const Theme& theme) const;
  Insets insets(const Scale& scale, const detail::TextRenderer& text, const Theme& theme) const;
  void draw(cairo_t* cr, const Scale& scale, const detail::TextRenderer& text, const Theme& theme) const;
  void draw_axes(cairo_t* cr, const Scale& scale, const detail::TextRenderer& text, const Theme& theme) const;
  Arranged arrange(const Scale& scale, const detail::TextRenderer& text, const Theme& theme) const;
  // Sets out.legend (and, for LegendLoc::Best, out.legend_badness) clear of what `out` holds.
  void place_legend(const Scale& scale, const detail::TextRenderer& text, const Theme& theme, Arranged& out) const;
  // Size of the legend box [pt]; zero when no artist has a label.
  std::pair<double, double> legend_size(const detail::TextRenderer& text, const Theme& theme) const;
  // Whether LegendLoc::Best (or Outside) puts the legend outside at this scale.
  bool legend_outside(const Scale& scale, const detail::TextRenderer& text, const Theme& theme) const;
  PanelGeometry geometry(const Scale& scale, const detail::TextRenderer& text, const Theme& theme) const;
  void draw_legend(cairo_t* cr, const Rect& box, const detail::TextRenderer& text, const Theme& theme) const;

  AxisState x_, y_;
  std::string title_;
  std::string caption_;
  double margin_ = 0.05;
  bool grid_ = false;
  bool equal_aspect_ = false;
  Anchor aspect_anchor_ = Anchor::Center;
  Frame frame_ = Frame::Box;
  std::optional<LegendLoc> legend_;
  std::size_t colors_used_ = 0;
  std::vector<std::unique_ptr<detail::Artist>> artists_;
};

}  // namespace kneewalk::plot
