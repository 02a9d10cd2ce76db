#include "plot/text.hpp"

#include <fontconfig/fontconfig.h>
#include <pango/pangocairo.h>
#include <pango/pangofc-fontmap.h>

#include <memory>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace kneewalk::plot::detail {
namespace {

// A fontconfig configuration that knows only the DejaVu directory and none of
// the system or user fonts.conf rules (aliases, hinting, substitutes), so they
// cannot change which glyphs are used. The cache directories only save the
// font scan; without any, fontconfig also complains on stderr. Built once.
FcConfig* dejavu_config() {
  static FcConfig* const config = [] {
    const std::string xml = std::string("<?xml version=\"1.0\"?><fontconfig><dir>") + KNEEWALK_PLOT_FONT_DIR +
                            "</dir><cachedir>/var/cache/fontconfig</cachedir>"
                            "<cachedir prefix=\"xdg\">fontconfig</cachedir></fontconfig>";
    FcConfig* c = FcConfigCreate();
    bool found = false;
    if (c && FcConfigParseAndLoadFromMemory(c, reinterpret_cast<const FcChar8*>(xml.c_str()), FcTrue) &&
        FcConfigBuildFonts(c)) {
      if (FcFontSet* fonts = FcConfigGetFonts(c, FcSetSystem)) {
        for (int i = 0; i < fonts->nfont && !found; ++i) {
          FcChar8* family = nullptr;
          found = FcPatternGetString(fonts->fonts[i], FC_FAMILY, 0, &family) == FcResultMatch &&
                  std::string(reinterpret_cast<char*>(family)) == "DejaVu Sans";
        }
      }
    }
    if (!found) {
      if (c) FcConfigDestroy(c);
      throw std::runtime_error(std::string("kneewalk::plot: no \"DejaVu Sans\" font in ") + KNEEWALK_PLOT_FONT_DIR +
                               " (install fonts-dejavu-core)");
    }
    return c;
  }();
  return config;
}

struct GObjectDeleter {
  void operator()(gpointer p) const { g_object_unref(p); }
};

// Pango 1.50's <sub> and <sup> scale the glyphs by font metrics taken in
// device units, so under the dpi/72 scale of PNG output subscripts come out
// several times too large. The same shift with a plain relative size is
// immune, and matches across PNG, PDF and SVG.
std::string pango_markup(const std::string& markup) {
  static constexpr std::pair<std::string_view, std::string_view> kTags[] = {
      {"<sub>", "<span baseline_shift=\"subscript\" size=\"70%\">"},
      {"<sup>", "<span baseline_shift=\"superscript\" size=\"70%\">"},
      {"</sub>", "</span>"},
      {"</sup>", "</span>"}};
  std::string out;
  out.reserve(markup.size());
  for (std::size_t i = 0; i < markup.size();) {
    bool replaced = false;
    for (const auto& [tag, span] : kTags) {
      if (markup.compare(i, tag.size(), tag) == 0) {
        out += span;
        i += tag.size();
        replaced = true;
        break;
      }
    }
    if (!replaced) out += markup[i++];
  }
  return out;
}

}  // namespace

// Pango font maps are not thread-safe, so each thread gets its own (all share the config).
PangoFontMap* font_map() {
  thread_local const std::unique_ptr<PangoFontMap, GObjectDeleter> map = [] {
    FcConfig* config = dejavu_config();
    PangoFontMap* m = pango_cairo_font_map_new_for_font_type(CAIRO_FONT_TYPE_FT);
    pango_fc_font_map_set_config(PANGO_FC_FONT_MAP(m), config);
    return std::unique_ptr<PangoFontMap, GObjectDeleter>(m);
  }();
  return map.get();
}

void set_font_options(PangoContext* ctx) {
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_subpixel_order(options, CAIRO_SUBPIXEL_ORDER_DEFAULT);
  pango_cairo_context_set_font_options(ctx, options);
  cairo_font_options_destroy(options);
}

void check_markup(const std::string& markup) {
  GError* error = nullptr;
  if (!pango_parse_markup(markup.c_str(), -1, 0, nullptr, nullptr, nullptr, &error)) {
    std::string why = error ? error->message : "unknown error";
    g_clear_error(&error);
    throw std::invalid_argument("kneewalk::plot: invalid Pango markup \"" + markup + "\": " + why);
  }
}

TextRenderer::TextRenderer(cairo_t* cr) : cr_(cr), ctx_(pango_font_map_create_context(font_map())) {
  pango_cairo_update_context(cr_, ctx_);
  // Sizes in points are then sizes in user units (Pango assumes 96 dpi otherwise).
  pango_cairo_context_set_resolution(ctx_, 72.0);
  // Unhinted metrics and unrounded positions: layout is independent of the
  // output resolution, so PNG, PDF and SVG place every glyph identically.
  pango_context_set_round_glyph_positions(ctx_, FALSE);
  set_font_options(ctx_);
}

TextRenderer::~TextRenderer() { g_object_unref(ctx_); }

PangoLayout* TextRenderer::layout(const std::string& markup, const TextFont& font) const {
  PangoLayout* layout = pango_layout_new(ctx_);
  PangoFontDescription* desc = pango_font_description_new();
  pango_font_description_set_family(desc, font.family.c_str());
  pango_font_description_set_size(desc, static_cast<int>(font.size * PANGO_SCALE + 0.5));
  pango_font_description_set_weight(desc, font.bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
  pango_layout_set_font_description(layout, desc);
  pango_font_description_free(desc);
  if (font.wrap > 0.0) {
    pango_layout_set_width(layout, static_cast<int>(font.wrap * PANGO_SCALE));
    pango_layout_set_wrap(layout, PANGO_WRAP_WORD);
    pango_layout_set_alignment(layout, PANGO_ALIGN_CENTER);
  }
  pango_layout_set_markup(layout, pango_markup(markup).c_str(), -1);
  return layout;
}

TextSize TextRenderer::measure(const std::string& markup, const TextFont& font) const {
  PangoLayout* l = layout(markup, font);
  PangoRectangle logical;
  pango_layout_get_extents(l, nullptr, &logical);
  g_object_unref(l);
  return {static_cast<double>(logical.width) / PANGO_SCALE, static_cast<double>(logical.height) / PANGO_SCALE};
}

void TextRenderer::draw(const std::string& markup, const TextFont& font, Point at, Anchor anchor, const Color& color,
                        double angle) const {
  PangoLayout* l = layout(markup, font);
  PangoRectangle logical;
  pango_layout_get_extents(l, nullptr, &logical);
  const TextSize size{static_cast<double>(logical.width) / PANGO_SCALE,
                      static_cast<double>(logical.height) / PANGO_SCALE};
  const Point off = anchor_offset(anchor, size);
  cairo_save(cr_);
  cairo_translate(cr_, at.x, at.y);
  cairo_rotate(cr_, -angle);
  // The logical rectangle of a wrapped layout may not start at x = 0.
  cairo_move_to(cr_, off.x - static_cast<double>(logical.x) / PANGO_SCALE,
                off.y - static_cast<double>(logical.y) / PANGO_SCALE);
  cairo_set_source_rgba(cr_, color.r, color.g, color.b, color.a);
  pango_cairo_update_layout(cr_, l);
  pango_cairo_show_layout(cr_, l);
  cairo_restore(cr_);
  g_object_unref(l);
}

Point anchor_offset(Anchor a, TextSize s) {
  double fx = 0.5;
  double fy = 0.5;
  switch (a) {
    case Anchor::TopLeft:
      fx = 0.0;
      fy = 0.0;
      break;
    case Anchor::Top: fy = 0.0; break;
    case Anchor::TopRight:
      fx = 1.0;
      fy = 0.0;
      break;
    case Anchor::Left: fx = 0.0; break;
    case Anchor::Center: break;
    case Anchor::Right: fx = 1.0; break;
    case Anchor::BottomLeft:
      fx = 0.0;
      fy = 1.0;
      break;
    case Anchor::Bottom: fy = 1.0; break;
    case Anchor::BottomRight:
      fx = 1.0;
      fy = 1.0;
      break;
  }
  return {-fx * s.w, -fy * s.h};
}

}  // namespace kneewalk::plot::detail
