#include "plot/figure.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <pango/pango.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/build_info.hpp"
#include "plot/cairo_util.hpp"
#include "plot/output.hpp"
#include "plot/text.hpp"

namespace kneewalk::plot {

struct Figure::Plan {
  Rect cell;
  Axes::Scale scale;
};

namespace {

std::vector<double> checked_ratios(std::vector<double> r, int n, const char* what) {
  if (static_cast<int>(r.size()) != n ||
      !std::all_of(r.begin(), r.end(), [](double v) { return std::isfinite(v) && v > 0; }))
    throw std::invalid_argument(std::string("kneewalk::plot: ") + what + " needs " + std::to_string(n) +
                                " positive values");
  return r;
}

// Offsets and lengths of n tracks sharing `length` by `ratios`, `gap` apart.
std::vector<std::pair<double, double>> tracks(double start, double length, double gap,
                                              const std::vector<double>& ratios) {
  const double total = std::accumulate(ratios.begin(), ratios.end(), 0.0);
  const double usable = length - gap * (static_cast<double>(ratios.size()) - 1);
  std::vector<std::pair<double, double>> out;
  double at = start;
  for (double r : ratios) {
    out.emplace_back(at, usable * r / total);
    at += usable * r / total + gap;
  }
  return out;
}

void check_cairo(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("kneewalk::plot: ") + what + ": " + cairo_status_to_string(status));
}

}  // namespace

Format format_for(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return Format::Png;
  if (ext == ".pdf") return Format::Pdf;
  if (ext == ".svg") return Format::Svg;
  throw std::invalid_argument("kneewalk::plot: cannot save '" + path.string() +
                              "': " + (ext.empty() ? std::string("no extension") : "unknown extension '" + ext + "'") +
                              " (use .png, .pdf or .svg)");
}

Figure::Figure(PhysicalSize size, int rows, int cols)
    : size_(size),
      rows_(rows),
      cols_(cols),
      width_ratios_(std::max(cols, 1), 1.0),
      height_ratios_(std::max(rows, 1), 1.0) {
  if (!(std::isfinite(size.width_pt) && size.width_pt > 0 && std::isfinite(size.height_pt) && size.height_pt > 0))
    throw std::invalid_argument("kneewalk::plot: figure size must be positive");
  if (rows < 1 || cols < 1) throw std::invalid_argument("kneewalk::plot: figure grid needs rows, cols >= 1");
  metadata_[meta::commit] = build::commit();
  metadata_[meta::versions] = std::string("kneewalk ") + build::version() + ", cairo " + cairo_version_string() +
                              ", pango " + pango_version_string();
}

Figure::~Figure() = default;
Figure::Figure(Figure&&) noexcept = default;
Figure& Figure::operator=(Figure&&) noexcept = default;

Axes& Figure::add_panel(int row, int col, int row_span, int col_span) {
  if (row < 0 || col < 0 || row_span < 1 || col_span < 1 || row + row_span > rows_ || col + col_span > cols_)
    throw std::out_of_range("kneewalk::plot: panel outside the " + std::to_string(rows_) + "x" + std::to_string(cols_) +
                            " grid");
  for (const Panel& p : panels_) {
    const bool rows_meet = row < p.row + p.row_span && p.row < row + row_span;
    const bool cols_meet = col < p.col + p.col_span && p.col < col + col_span;
    if (rows_meet && cols_meet) throw std::invalid_argument("kneewalk::plot: panel overlaps an earlier panel");
  }
  panels_.push_back({row, col, row_span, col_span, std::make_unique<Axes>()});
  return *panels_.back().axes;
}

Figure& Figure::set_width_ratios(std::vector<double> ratios) {
  width_ratios_ = checked_ratios(std::move(ratios), cols_, "set_width_ratios");
  return *this;
}

Figure& Figure::set_height_ratios(std::vector<double> ratios) {
  height_ratios_ = checked_ratios(std::move(ratios), rows_, "set_height_ratios");
  return *this;
}

Figure& Figure::set_panel_labels(PanelLabels mode) {
  labels_ = mode;
  return *this;
}

Figure& Figure::set_background(Color c) {
  background_ = c;
  return *this;
}

Figure& Figure::set_dpi(double dpi) {
  if (!(std::isfinite(dpi) && dpi > 0)) throw std::invalid_argument("kneewalk::plot: dpi must be positive");
  dpi_ = dpi;
  return *this;
}

std::pair<int, int> Figure::pixel_size() const {
  return {static_cast<int>(std::lround(size_.width_pt / 72.0 * dpi_)),
          static_cast<int>(std::lround(size_.height_pt / 72.0 * dpi_))};
}

Figure& Figure::set_metadata(const std::string& key, std::string value) {
  metadata_[key] = std::move(value);
  return *this;
}

Figure& Figure::set_date(std::string iso8601) {
  date_ = std::move(iso8601);
  return *this;
}

std::string Figure::panel_label(std::size_t index) const {
  std::string letters;
  for (std::size_t n = index + 1; n > 0; n = (n - 1) / 26)
    letters.insert(letters.begin(), static_cast<char>('a' + (n - 1) % 26));
  return "(" + letters + ")";
}

std::vector<Rect> Figure::cells() const {
  const double m = theme_.margin;
  const auto xs = tracks(m, size_.width_pt - 2 * m, theme_.hspace, width_ratios_);
  const auto ys = tracks(m, size_.height_pt - 2 * m, theme_.vspace, height_ratios_);
  std::vector<Rect> out;
  for (const Panel& p : panels_) {
    const auto& [x0, w0] = xs[p.col];
    const auto& [xn, wn] = xs[p.col + p.col_span - 1];
    const auto& [y0, h0] = ys[p.row];
    const auto& [yn, hn] = ys[p.row + p.row_span - 1];
    out.push_back({x0, y0, xn + wn - x0, yn + hn - y0});
  }
  return out;
}

std::vector<Figure::Plan> Figure::plan(const detail::TextRenderer& text) const {
  const std::vector<Rect> cell = cells();
  const std::size_t n = panels_.size();
  const detail::TextFont label_font{theme_.font_family, theme_.panel_label_size, true};
  // Room the figure itself needs in each cell: the corner label or the caption.
  std::vector<double> label_top(n, 0.0), caption_bottom(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (labels_ == PanelLabels::Corner) label_top[i] = text.measure(panel_label(i), label_font).h + theme_.pad;
    if (labels_ == PanelLabels::Caption) {
      const detail::TextFont f{theme_.font_family, theme_.font_size, false, cell[i].w};
      caption_bottom[i] = text.measure("<b>" + panel_label(i) + "</b> " + panels_[i].axes->caption_, f).h + theme_.pad;
    }
  }

  // Tick labels set the insets, and the plotting area they leave sets the ticks:
  // iterate from a rough area until the labels stop changing (two or three rounds).
  std::vector<Plan> plans(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Rect& c = cell[i];
    plans[i].cell = c;
    plans[i].scale = panels_[i].axes->resolve({c.x + 0.15 * c.w, c.y + 0.1 * c.h, 0.8 * c.w, 0.75 * c.h}, text, theme_);
  }
  for (int round = 0; round < 4; ++round) {
    std::vector<Axes::Insets> in(n);
    for (std::size_t i = 0; i < n; ++i) {
      in[i] = panels_[i].axes->insets(plans[i].scale, text, theme_);
      in[i].top = std::max(in[i].top, label_top[i]);
      in[i].bottom += caption_bottom[i];
    }
    // Panels starting in the same column share a left edge, and so on, so frames line up.
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        const Panel& a = panels_[i];
        const Panel& b = panels_[j];
        if (a.col == b.col) in[i].left = std::max(in[i].left, in[j].left);
        if (a.col + a.col_span == b.col + b.col_span) in[i].right = std::max(in[i].right, in[j].right);
        if (a.row == b.row) in[i].top = std::max(in[i].top, in[j].top);
        if (a.row + a.row_span == b.row + b.row_span) in[i].bottom = std::max(in[i].bottom, in[j].bottom);
      }
    }
    bool settled = true;
    for (std::size_t i = 0; i < n; ++i) {
      const Rect& c = cell[i];
      const Rect area{c.x + in[i].left, c.y + in[i].top, c.w - in[i].left - in[i].right,
                      c.h - in[i].top - in[i].bottom};
      if (area.w <= 1.0 || area.h <= 1.0)
        throw std::runtime_error("kneewalk::plot: panel " + panel_label(i) +
                                 " has no room left for its plotting area; enlarge the figure");
      Axes::Scale next = panels_[i].axes->resolve(area, text, theme_);
      // A legend with no free place inside moves out, and the next round makes room for it.
      next.legend_outside = panels_[i].axes->legend_outside(next, text, theme_);
      settled = settled && next.xlabels == plans[i].scale.xlabels && next.ylabels == plans[i].scale.ylabels &&
                next.legend_outside == plans[i].scale.legend_outside;
      plans[i].scale = std::move(next);
    }
    if (settled) break;
  }
  return plans;
}

std::vector<PanelLayout> Figure::layout() const {
  // Layout uses unhinted metrics, so a scratch surface measures as any output would.
  const detail::SurfacePtr scratch(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
  const detail::ContextPtr cr(cairo_create(scratch.get()));
  const detail::TextRenderer text(cr.get());
  std::vector<PanelLayout> out;
  for (Plan& p : plan(text))
    out.push_back(
        {p.cell, p.scale.transform.area(), p.scale.transform, std::move(p.scale.xticks), std::move(p.scale.yticks)});
  return out;
}

std::vector<PanelGeometry> Figure::geometry() const {
  const detail::SurfacePtr scratch(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
  const detail::ContextPtr cr(cairo_create(scratch.get()));
  const detail::TextRenderer text(cr.get());
  const std::vector<Plan> plans = plan(text);
  std::vector<PanelGeometry> out;
  for (std::size_t i = 0; i < plans.size(); ++i) out.push_back(panels_[i].axes->geometry(plans[i].scale, text, theme_));
  return out;
}

void Figure::draw(cairo_t* cr) const {
  cairo_save(cr);
  if (background_.a > 0) {
    cairo_rectangle(cr, 0, 0, size_.width_pt, size_.height_pt);
    detail::set_color(cr, background_);
    cairo_fill(cr);
  }
  const detail::TextRenderer text(cr);
  const std::vector<Plan> plans = plan(text);
  for (std::size_t i = 0; i < plans.size(); ++i) {
    panels_[i].axes->draw(cr, plans[i].scale, text, theme_);
    const Rect& c = plans[i].cell;
    if (labels_ == PanelLabels::Corner) {
      text.draw(panel_label(i), {theme_.font_family, theme_.panel_label_size, true}, {c.x, c.y}, Anchor::TopLeft,
                theme_.frame_color);
    } else if (labels_ == PanelLabels::Caption) {
      const detail::TextFont f{theme_.font_family, theme_.font_size, false, c.w};
      text.draw("<b>" + panel_label(i) + "</b> " + panels_[i].axes->caption_, f, {c.x + c.w / 2, c.bottom()},
                Anchor::Bottom, theme_.frame_color);
    }
  }
  cairo_restore(cr);
}

std::string Figure::render(Format format) const {
  std::string out;
  if (format == Format::Png) {
    const auto [w, h] = pixel_size();
    // Cairo's image surfaces stop at 32767 pixels a side.
    if (w > 32767 || h > 32767) throw std::runtime_error("kneewalk::plot: PNG would exceed 32767 pixels a side");
    const detail::SurfacePtr surface(
        cairo_image_surface_create(background_.a >= 1.0 ? CAIRO_FORMAT_RGB24 : CAIRO_FORMAT_ARGB32, w, h));
    check_cairo(cairo_surface_status(surface.get()), "PNG surface");
    {
      const detail::ContextPtr cr(cairo_create(surface.get()));
      cairo_scale(cr.get(), dpi_ / 72.0, dpi_ / 72.0);
      draw(cr.get());
      check_cairo(cairo_status(cr.get()), "drawing");
    }
    cairo_surface_flush(surface.get());
    return png_add_text(png_add_dpi(detail::encode_png(surface.get()), dpi_), metadata_);
  }

  const bool pdf = format == Format::Pdf;
  const detail::SurfacePtr surface(
      pdf ? cairo_pdf_surface_create_for_stream(detail::append_to_string, &out, size_.width_pt, size_.height_pt)
          : cairo_svg_surface_create_for_stream(detail::append_to_string, &out, size_.width_pt, size_.height_pt));
  check_cairo(cairo_surface_status(surface.get()), pdf ? "PDF surface" : "SVG surface");
  if (pdf) {
    auto set = [&](cairo_pdf_metadata_t key, const std::string& value) {
      if (!value.empty()) cairo_pdf_surface_set_metadata(surface.get(), key, value.c_str());
    };
    auto get = [&](const char* key) {
      const auto it = metadata_.find(key);
      return it == metadata_.end() ? std::string() : it->second;
    };
    std::string keywords;
    for (const auto& [k, v] : metadata_) keywords += (keywords.empty() ? "" : "; ") + k + "=" + v;
    set(CAIRO_PDF_METADATA_TITLE, get(meta::figure_id));
    set(CAIRO_PDF_METADATA_SUBJECT, get(meta::parameters));
    set(CAIRO_PDF_METADATA_KEYWORDS, keywords);
    // No parentheses: Cairo would then store the string as UTF-16 hex, unreadable to grep.
    set(CAIRO_PDF_METADATA_CREATOR, std::string("kneewalk ") + build::version() + ", commit " + get(meta::commit));
    // Without these Cairo stamps the current time, and no two renders would match.
    set(CAIRO_PDF_METADATA_CREATE_DATE, date_);
    set(CAIRO_PDF_METADATA_MOD_DATE, date_);
  } else {
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PT);
  }
  {
    const detail::ContextPtr cr(cairo_create(surface.get()));
    draw(cr.get());
    check_cairo(cairo_status(cr.get()), "drawing");
  }
  cairo_surface_finish(surface.get());
  check_cairo(cairo_surface_status(surface.get()), pdf ? "PDF output" : "SVG output");
  return pdf ? out : detail::svg_add_metadata(detail::svg_normalize(out), metadata_);
}

void Figure::save(const std::filesystem::path& path) const { save_together({path}); }

void Figure::save_together(const std::vector<std::filesystem::path>& paths) const {
  std::vector<Format> formats;
  for (const auto& p : paths) {
    formats.push_back(format_for(p));  // before any work, and before touching the disk
    io::check_replaceable(p.string());
  }
  io::FileSet set;
  for (std::size_t i = 0; i < paths.size(); ++i) set.add(paths[i].string(), render(formats[i]));
  set.commit();
}

}  // namespace kneewalk::plot
