// make basin3d: the 3-D basin as three orthogonal planes through the fixed point plus a
// projection along θ1.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "draw/basin_plot.hpp"
#include "draw/figure_render.hpp"

namespace kneewalk::figures {

void basin3d_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 1);
  const nlohmann::json side = io::read_sidecar(path);
  const nlohmann::json& grid = side.at("grids").at(0);
  const nlohmann::json& fp = side.at("fixed_point").at("section");
  plot::Figure fig = make_figure(spec, 2, 2, side);
  fig.set_panel_labels(plot::PanelLabels::Caption);

  // The grid plane nearest the fixed point along each axis (axis k varies coordinate k).
  auto nearest = [&](int k) {
    const auto& a = grid.at("axes")[k];
    const double lo = a.at("lo"), hi = a.at("hi");
    const int n = a.at("n");
    const int i = static_cast<int>(std::lround((fp[k].get<double>() - lo) / (hi - lo) * (n - 1)));
    return std::clamp(i, 0, n - 1);
  };
  const int panels[3][3] = {{0, 0, 0}, {0, 1, 2}, {1, 0, 1}};  // row, col, fixed axis
  for (const auto& p : panels) {
    const BasinRaster r(d, grid, p[2], nearest(p[2]));
    plot::Axes& ax = fig.add_panel(p[0], p[1]);
    draw_slice(ax, r, r.membership(), fp);
    ax.set_caption("plane " + r.caption(fp));
  }
  // Projection along θ1: share of each (θ̇1, θ̇2) column in the basin, as grey.
  const int n0 = grid.at("axes")[0].at("n");
  BasinRaster first(d, grid, 0, 0);
  std::vector<int> members(static_cast<std::size_t>(first.x_axis.n * first.y_axis.n), 0);
  for (int i = 0; i < n0; ++i) {
    const BasinRaster r(d, grid, 0, i);
    for (int iy = 0; iy < r.y_axis.n; ++iy)
      for (int ix = 0; ix < r.x_axis.n; ++ix)
        members[static_cast<std::size_t>(ix + r.x_axis.n * iy)] += r.at(ix, iy) == 0;
  }
  plot::Raster proj{first.x_axis.n, first.y_axis.n, 3, {}, false};
  for (int m : members) {
    const auto v = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - std::sqrt(double(m) / n0))));
    for (int k = 0; k < 3; ++k) proj.pixels.push_back(v);
  }
  plot::Axes& ax = fig.add_panel(1, 1);
  ax.image(proj, first.cell_x(), first.cell_y());
  ax.set_xlim(first.x_axis.lo_plot(), first.x_axis.hi_plot()).set_ylim(first.y_axis.lo_plot(), first.y_axis.hi_plot());
  ax.set_xlabel(first.x_axis.label()).set_ylabel(first.y_axis.label()).set_caption("projection along θ<sub>1</sub>");
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
