#pragma once
// A figure: physical size, a grid of labelled panels, provenance, and output
// to PNG, PDF or SVG from the same drawing code.
#include <cairo.h>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "plot/axes.hpp"
#include "plot/geometry.hpp"
#include "plot/png_meta.hpp"
#include "plot/style.hpp"

namespace kneewalk::plot {

struct PhysicalSize {
  double width_pt = 0.0;
  double height_pt = 0.0;
  static constexpr PhysicalSize points(double w, double h) { return {w, h}; }
  static constexpr PhysicalSize inches(double w, double h) { return {72.0 * w, 72.0 * h}; }
  static constexpr PhysicalSize mm(double w, double h) { return {72.0 / 25.4 * w, 72.0 / 25.4 * h}; }
};

enum class Format { Png, Pdf, Svg };

// The format for a file name's extension (case-insensitive .png, .pdf, .svg);
// throws std::invalid_argument naming the path otherwise.
Format format_for(const std::filesystem::path& path);

// "(a)", "(b)", ... at each cell's top-left corner, or as "(a) caption" centred
// under the panel (journal style, with Axes::set_caption), or not at all.
enum class PanelLabels { Corner, Caption, None };

// Well-known provenance keys. Every figure starts with commit and versions set.
namespace meta {
inline constexpr const char* figure_id = "figure_id";    // PDF Title
inline constexpr const char* parameters = "parameters";  // PDF Subject
inline constexpr const char* commit = "commit";
inline constexpr const char* versions = "versions";
}  // namespace meta

// Where a panel ended up, in figure points (y down).
struct PanelLayout {
  Rect cell;  // the grid cells it spans
  Rect plot;  // its plotting area
  Transform transform;
  std::vector<double> xticks, yticks;
};

class Figure {
 public:
  explicit Figure(PhysicalSize size, int rows = 1, int cols = 1);
  ~Figure();
  Figure(Figure&&) noexcept;
  Figure& operator=(Figure&&) noexcept;

  // A panel over rows [row, row + row_span) and columns [col, col + col_span).
  // Panels are labelled (a), (b), ... in the order they are added. Throws
  // std::out_of_range outside the grid, std::invalid_argument on overlap.
  Axes& add_panel(int row, int col, int row_span = 1, int col_span = 1);
  Figure& set_width_ratios(std::vector<double> ratios);
  Figure& set_height_ratios(std::vector<double> ratios);
  Figure& set_panel_labels(PanelLabels mode);
  Figure& set_background(Color c);  // alpha 0 gives a transparent PNG
  Figure& set_dpi(double dpi);      // PNG resolution; default 300
  double dpi() const { return dpi_; }
  // PNG size: round(size_in_inches * dpi) per side.
  std::pair<int, int> pixel_size() const;
  PhysicalSize size() const { return size_; }
  Theme& theme() { return theme_; }
  const Theme& theme() const { return theme_; }

  Figure& set_metadata(const std::string& key, std::string value);
  const Metadata& metadata() const { return metadata_; }
  // PDF creation and modification date, ISO 8601 ("2024-05-01T12:00:00Z").
  // Fixed so the bytes depend on the input only; default 1970-01-01T00:00:00Z.
  Figure& set_date(std::string iso8601);

  std::vector<PanelLayout> layout() const;
  // Per panel, in the order added: where its legend and labels went and what it draws there.
  std::vector<PanelGeometry> geometry() const;
  // Draws onto any cairo_t whose user units are points.
  void draw(cairo_t* cr) const;
  // The bytes of a complete file; the same figure gives the same bytes.
  std::string render(Format format) const;
  // Renders, then writes atomically (io/atomic_file). Throws
  // std::invalid_argument for an unknown extension, std::runtime_error when
  // the file cannot be written; both name the path and leave no file.
  void save(const std::filesystem::path& path) const;
  // Every format, committed as one set: all or none of the files are replaced, and the last
  // path is renamed last (the one a Makefile rule names).
  void save_together(const std::vector<std::filesystem::path>& paths) const;

 private:
  struct Panel {
    int row, col, row_span, col_span;
    std::unique_ptr<Axes> axes;
  };
  struct Plan;  // layout plus per-panel scales, see figure.cpp

  std::vector<Plan> plan(const detail::TextRenderer& text) const;
  std::vector<Rect> cells() const;
  std::string panel_label(std::size_t index) const;

  PhysicalSize size_;
  int rows_, cols_;
  std::vector<double> width_ratios_, height_ratios_;
  std::vector<Panel> panels_;
  PanelLabels labels_ = PanelLabels::Corner;
  Color background_ = palette::white;
  double dpi_ = 300.0;
  Theme theme_;
  Metadata metadata_;
  std::string date_ = "1970-01-01T00:00:00Z";
};

}  // namespace kneewalk::plot
