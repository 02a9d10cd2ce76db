#pragma once
// Visual attributes of artists: colours, line styles, markers, text.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "plot/geometry.hpp"

namespace kneewalk::plot {

struct Color {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  double a = 1.0;

  static constexpr Color hex(std::uint32_t rgb, double alpha = 1.0) {
    return {((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0, alpha};
  }
  constexpr Color with_alpha(double alpha) const { return {r, g, b, alpha}; }
  bool operator==(const Color&) const = default;
};

// Okabe-Ito: distinguishable with the common colour-vision deficiencies and in greyscale print.
namespace palette {
inline constexpr Color black = Color::hex(0x000000);
inline constexpr Color white = Color::hex(0xffffff);
inline constexpr Color grey = Color::hex(0x808080);
inline constexpr Color orange = Color::hex(0xE69F00);
inline constexpr Color sky_blue = Color::hex(0x56B4E9);
inline constexpr Color green = Color::hex(0x009E73);
inline constexpr Color yellow = Color::hex(0xF0E442);
inline constexpr Color blue = Color::hex(0x0072B2);
inline constexpr Color vermillion = Color::hex(0xD55E00);
inline constexpr Color purple = Color::hex(0xCC79A7);
// Colours given in turn to series that do not name one.
inline constexpr std::array<Color, 7> cycle = {blue, vermillion, green, orange, purple, sky_blue, black};
}  // namespace palette

enum class LineStyle { Solid, Dashed, DashDot, Dotted, None };

// Cairo dash array [pt] for a style at a line width; empty for Solid and None.
// Lengths scale with the width (never below that of a 1 pt line) so thick
// dashed lines keep their look; Dotted is zero-length dashes drawn with round caps.
std::vector<double> dash_pattern(LineStyle style, double width_pt);

enum class Marker { None, Circle, Square, Diamond, Triangle };

// Lines, marker series and reference lines.
struct SeriesStyle {
  std::optional<Color> color{};  // unset: the axes' next palette::cycle colour
  double width = 1.0;            // line width [pt]
  LineStyle line = LineStyle::Solid;
  Marker marker = Marker::None;
  double marker_size = 4.0;   // marker extent [pt]
  bool marker_filled = true;  // false: outline only
  std::string label{};        // legend entry (Pango markup); empty: not in the legend
};

// Filled regions (fill_between, polygons).
struct FillStyle {
  std::optional<Color> color{};  // unset: the axes' next palette::cycle colour
  double opacity = 0.3;          // multiplies the colour's alpha
  std::optional<Color> edge{};   // outline colour; unset: no outline
  double edge_width = 0.5;       // [pt]
  std::string label{};
};

struct TextStyle {
  double size = 0.0;  // [pt]; 0: the figure theme's font_size
  Color color = palette::black;
  Anchor anchor = Anchor::Center;
  bool bold = false;
  Point offset{};  // shift from the anchored position [pt], x right and y down (labels beside a mark)
  // Placement clear of what is drawn: the text may leave `anchor` for any compass place around
  // its point, `gap` points clear (then 2 and 3 gaps), taking the first whose box crosses no
  // drawn line and no other label of its axes (the fewest when none is free). `offset` is
  // then ignored. Off: the text stays where `anchor` and `offset` pin it.
  bool avoid = false;
  double gap = 2.5;  // [pt]
};

struct ArrowStyle {
  Color color = palette::black;
  double width = 0.6;        // shaft [pt]
  double head_length = 4.0;  // [pt]
  double head_width = 3.0;   // [pt]
  double gap = 1.5;          // space left between the text box and the shaft start [pt]
};

// Figure-wide typography and spacing, in points. Defaults suit an 8 pt journal figure.
struct Theme {
  std::string font_family = "DejaVu Sans";  // the only family the private font set holds
  double font_size = 8.0;                   // axis labels, titles, legends, annotations
  double tick_font_size = 7.0;
  double panel_label_size = 9.0;  // "(a)", bold
  double frame_width = 0.6;
  double tick_length = 3.0;
  double tick_width = 0.6;
  double grid_width = 0.4;
  Color grid_color = Color::hex(0xdddddd);
  Color frame_color = palette::black;
  double pad = 2.5;     // between ticks, tick labels, axis labels [pt]
  double margin = 4.0;  // around the whole figure [pt]
  double hspace = 8.0;  // between panel cells, horizontally [pt]
  double vspace = 8.0;  // between panel cells, vertically [pt]
};

}  // namespace kneewalk::plot
