#pragma once
// Rasters of basin-of-attraction datasets (kneewalk basin, Fig. 15, make basin3d): a grid's
// (or a volume plane's) classes as a categorical image, with axes in the paper's coordinates
// (the support-leg angle θ1 ≤ 0 is shown as its magnitude).
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/dataset.hpp"
#include "plot/axes.hpp"

namespace kneewalk::figures {

// The classes of analysis::BasinClass, by the names the datasets use.
inline constexpr int kBasinClassCountR = 8;
int basin_class_index(const std::string& name);  // throws std::runtime_error on an unknown one
plot::Color class_color(int k);
std::string class_label(int k);  // legend text

struct PlotAxis {
  int coord = 0;  // 0: θ1, 1: θ̇1, 2: θ̇2
  double lo = 0.0, hi = 0.0;
  int n = 1;
  double value(int i) const { return n == 1 ? lo : lo + (hi - lo) * i / (n - 1); }
  double plot(double v) const { return coord == 0 ? -v : v; }
  double lo_plot() const { return plot(value(0)); }
  double hi_plot() const { return plot(value(n - 1)); }
  std::string label() const;
};

class BasinRaster {
 public:
  // A two-axis grid of the dataset (its "grids" entry in the sidecar).
  BasinRaster(const io::Dataset& d, const nlohmann::json& grid);
  // The plane of a three-axis grid where axis `fixed` has index `at`.
  BasinRaster(const io::Dataset& d, const nlohmann::json& grid, int fixed, int at);

  PlotAxis x_axis, y_axis;
  plot::Raster membership() const;  // black basin on white
  plot::Raster classes() const;     // coloured by class
  Interval cell_x() const;          // extent of the cells (nodes ± half a cell), plot units
  Interval cell_y() const;
  double plot_coord(const nlohmann::json& section_point, int which) const;  // which: 0 x, 1 y
  std::string caption(const nlohmann::json& fixed_point) const;             // e.g. "θ1 = −0.2548 rad"
  std::size_t count(int k) const;
  int at(int ix, int iy) const { return cls_[static_cast<std::size_t>(ix + x_axis.n * iy)]; }

 private:
  void load(const io::Dataset& d, const nlohmann::json& grid, int fixed, int at);
  std::vector<int> cls_;
  int fixed_coord_ = -1;
  double fixed_value_ = 0.0;
};

// What every basin panel draws: the raster over its cells, the fixed point as a white ring, the
// axes' limits at the grid's ends and their labels.
void draw_slice(plot::Axes& ax, const BasinRaster& r, const plot::Raster& image, const nlohmann::json& fixed_point);

std::string coord_symbol(int coord);  // Pango markup: θ<sub>1</sub>, θ̇<sub>1</sub>, θ̇<sub>2</sub>
std::string coord_unit(int coord);    // rad, rad/s

}  // namespace kneewalk::figures
