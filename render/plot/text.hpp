#pragma once
// Internal: text through Pango with a pinned font set and font options, so the
// same markup lays out and rasterises identically on every machine.
#include <cairo.h>

#include <string>

#include "plot/geometry.hpp"
#include "plot/style.hpp"

typedef struct _PangoContext PangoContext;
typedef struct _PangoFontMap PangoFontMap;
typedef struct _PangoLayout PangoLayout;

namespace kneewalk::plot::detail {

// The one font set-up of every text kneewalk draws (figures and the 2-D video): a font map that
// knows only the pinned DejaVu fonts (one per thread: Pango font maps are not thread-safe), and
// unhinted, greyscale-antialiased font options for a context made from it.
PangoFontMap* font_map();
void set_font_options(PangoContext* ctx);

// Throws std::invalid_argument naming the text when it is not valid Pango markup,
// so a typo fails where the label is set rather than when the figure is saved.
void check_markup(const std::string& markup);

struct TextSize {
  double w = 0.0;  // [pt]
  double h = 0.0;  // logical height: ascent + descent (+ sub/superscript shifts)
};

struct TextFont {
  std::string family;
  double size = 8.0;  // [pt]
  bool bold = false;
  double wrap = -1.0;  // wrap width [pt] (lines centred); <= 0: one line
};

// Pango context bound to one cairo_t for the duration of a drawing pass.
class TextRenderer {
 public:
  explicit TextRenderer(cairo_t* cr);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  TextSize measure(const std::string& markup, const TextFont& font) const;
  // Draws with the text's bounding box pinned at `at` by `anchor`, after
  // rotating by `angle` radians (counter-clockwise on the page) about `at`.
  void draw(const std::string& markup, const TextFont& font, Point at, Anchor anchor, const Color& color,
            double angle = 0.0) const;

 private:
  PangoLayout* layout(const std::string& markup, const TextFont& font) const;

  cairo_t* cr_;
  PangoContext* ctx_;
};

// Offset of the top-left corner from the anchor point for a box of size s.
Point anchor_offset(Anchor a, TextSize s);

}  // namespace kneewalk::plot::detail
