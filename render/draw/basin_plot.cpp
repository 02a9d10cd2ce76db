#include "draw/basin_plot.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <nlohmann/json.hpp>

namespace kneewalk::figures {

namespace {
const std::array<const char*, kBasinClassCountR> kNames = {
    "basin",   "fell",           "stepped-back", "settling-time-violated",
    "scuffed", "no-heel-strike", "other-gait",   "not-converged"};
const std::array<const char*, kBasinClassCountR> kLabels = {
    "basin",   "fell",           "stepped back", "<i>T</i> &lt; <i>T</i><sub>set</sub>",
    "scuffed", "no heel strike", "other gait",   "not converged"};
int coord_of(const std::string& name) {
  if (name == "theta1") return 0;
  if (name == "dtheta1") return 1;
  if (name == "dtheta2") return 2;
  throw std::runtime_error("basin data: unknown coordinate '" + name + "'");
}
PlotAxis axis_of(const nlohmann::json& a) {
  return {coord_of(a.at("coord").get<std::string>()), a.at("lo").get<double>(), a.at("hi").get<double>(),
          a.at("n").get<int>()};
}
}  // namespace

int basin_class_index(const std::string& name) {
  for (int k = 0; k < kBasinClassCountR; ++k)
    if (name == kNames[k]) return k;
  throw std::runtime_error("basin data: unknown class '" + name + "'");
}

plot::Color class_color(int k) {
  namespace p = plot::palette;
  static const std::array<plot::Color, kBasinClassCountR> c = {p::black,  p::vermillion, p::sky_blue, p::orange,
                                                               p::purple, p::grey,       p::green,    p::blue};
  return c.at(static_cast<std::size_t>(k));
}

std::string class_label(int k) { return kLabels.at(static_cast<std::size_t>(k)); }

std::string coord_symbol(int coord) {
  switch (coord) {
    case 0: return "θ<sub>1</sub>";
    case 1: return "θ̇<sub>1</sub>";
    default: return "θ̇<sub>2</sub>";
  }
}
std::string coord_unit(int coord) { return coord == 0 ? "rad" : "rad/s"; }

std::string PlotAxis::label() const {
  if (coord == 0) return "Support-leg angle −θ<sub>1</sub> [rad]";
  return (coord == 1 ? "Support-leg velocity " : "Swing-leg velocity ") + coord_symbol(coord) + " [rad/s]";
}

BasinRaster::BasinRaster(const io::Dataset& d, const nlohmann::json& grid) {
  if (grid.at("axes").size() != 2)
    throw std::runtime_error("basin data: grid " + grid.at("name").get<std::string>() + " is not a slice");
  load(d, grid, -1, 0);
}

BasinRaster::BasinRaster(const io::Dataset& d, const nlohmann::json& grid, int fixed, int at) {
  if (grid.at("axes").size() != 3)
    throw std::runtime_error("basin data: grid " + grid.at("name").get<std::string>() + " is not a volume");
  load(d, grid, fixed, at);
}

void BasinRaster::load(const io::Dataset& d, const nlohmann::json& grid, int fixed, int at) {
  const auto& axes = grid.at("axes");
  std::vector<int> free;
  for (int k = 0; k < static_cast<int>(axes.size()); ++k)
    if (k != fixed) free.push_back(k);
  x_axis = axis_of(axes[free[0]]);
  y_axis = axis_of(axes[free[1]]);
  const auto base = grid.at("base");
  if (fixed >= 0) {
    const PlotAxis f = axis_of(axes[fixed]);
    fixed_coord_ = f.coord;
    fixed_value_ = f.value(at);
  } else {
    for (int c = 0; c < 3; ++c)
      if (c != x_axis.coord && c != y_axis.coord) fixed_coord_ = c;
    fixed_value_ = base[fixed_coord_].get<double>();
  }
  cls_.assign(static_cast<std::size_t>(x_axis.n * y_axis.n), -1);
  const std::string name = grid.at("name").get<std::string>();
  const auto grids = d.strings("grid"), classes = d.strings("class");
  const char* idx_cols[3] = {"ix", "iy", "iz"};
  const auto i0 = d.numbers(idx_cols[free[0]]), i1 = d.numbers(idx_cols[free[1]]);
  const std::vector<double> iff = fixed >= 0 ? d.numbers(idx_cols[fixed]) : std::vector<double>(d.rows(), 0.0);
  for (std::size_t r = 0; r < d.rows(); ++r) {
    if (grids[r] != name || (fixed >= 0 && static_cast<int>(iff[r]) != at)) continue;
    const int ix = static_cast<int>(i0[r]), iy = static_cast<int>(i1[r]);
    if (ix < 0 || ix >= x_axis.n || iy < 0 || iy >= y_axis.n)
      throw std::runtime_error("basin data: index out of the grid");
    cls_[static_cast<std::size_t>(ix + x_axis.n * iy)] = basin_class_index(classes[r]);
  }
  for (int c : cls_)
    if (c < 0) throw std::runtime_error("basin data: grid " + name + " is incomplete (a shard? merge the parts first)");
}

plot::Raster BasinRaster::membership() const {
  plot::Raster r{x_axis.n, y_axis.n, 3, {}, false};
  r.pixels.reserve(cls_.size() * 3);
  for (int c : cls_)
    for (int k = 0; k < 3; ++k) r.pixels.push_back(c == 0 ? 0 : 255);
  return r;
}

plot::Raster BasinRaster::classes() const {
  plot::Raster r{x_axis.n, y_axis.n, 3, {}, false};
  r.pixels.reserve(cls_.size() * 3);
  for (int c : cls_) {
    const plot::Color col = class_color(c);
    for (double v : {col.r, col.g, col.b}) r.pixels.push_back(static_cast<std::uint8_t>(std::lround(255.0 * v)));
  }
  return r;
}

namespace {
Interval cells(const PlotAxis& a) {
  const double h = a.n > 1 ? (a.hi_plot() - a.lo_plot()) / (a.n - 1) : 1.0;
  return {a.lo_plot() - h / 2, a.hi_plot() + h / 2};
}
}  // namespace
Interval BasinRaster::cell_x() const { return cells(x_axis); }
Interval BasinRaster::cell_y() const { return cells(y_axis); }

double BasinRaster::plot_coord(const nlohmann::json& p, int which) const {
  const PlotAxis& a = which == 0 ? x_axis : y_axis;
  return a.plot(p[a.coord].get<double>());
}

std::string BasinRaster::caption(const nlohmann::json&) const {
  char buf[96];
  std::snprintf(buf, sizeof buf, " = %.4f %s", fixed_value_, coord_unit(fixed_coord_).c_str());
  std::string s = coord_symbol(fixed_coord_) + buf;
  // Typographic minus.
  if (const auto m = s.find(" = -"); m != std::string::npos) s.replace(m, 4, " = −");
  return s;
}

std::size_t BasinRaster::count(int k) const {
  std::size_t n = 0;
  for (int c : cls_) n += c == k;
  return n;
}

void draw_slice(plot::Axes& ax, const BasinRaster& r, const plot::Raster& image, const nlohmann::json& fixed_point) {
  ax.image(image, r.cell_x(), r.cell_y());
  const std::vector<double> x{r.plot_coord(fixed_point, 0)}, y{r.plot_coord(fixed_point, 1)};
  ax.scatter(x, y,
             {.color = plot::palette::white,
              .width = 1.0,
              .line = plot::LineStyle::None,
              .marker = plot::Marker::Circle,
              .marker_size = 5.0,
              .marker_filled = false});
  ax.set_xlim(r.x_axis.lo_plot(), r.x_axis.hi_plot()).set_ylim(r.y_axis.lo_plot(), r.y_axis.hi_plot());
  ax.set_xlabel(r.x_axis.label()).set_ylabel(r.y_axis.label());
}

}  // namespace kneewalk::figures
