// Beyond the paper: the basin of the controlled gait on Fig. 15's slice (b) — the uncontrolled
// basin at the reference A_m, the controlled one there, and the controlled one beyond the flip
// (black = basin, white circle = the panel's fixed point).
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "draw/basin_plot.hpp"
#include "draw/figure_render.hpp"

namespace kneewalk::figures {

void dfc_basin_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 1);
  const nlohmann::json side = io::read_sidecar(path);
  const nlohmann::json& grids = side.at("grids");
  plot::Figure fig = make_figure(spec, 1, static_cast<int>(grids.size()), side);
  fig.set_panel_labels(plot::PanelLabels::Caption);
  for (std::size_t k = 0; k < grids.size(); ++k) {
    const BasinRaster r(d, grids[k]);
    const nlohmann::json& s = side.at("summary").at(grids[k].at("name").get<std::string>());
    const nlohmann::json& fp = s.at("fixed_point");
    plot::Axes& ax = fig.add_panel(0, static_cast<int>(k));
    draw_slice(ax, r, r.membership(), fp);
    ax.set_xticks({0, 0.1, 0.2, 0.3, 0.4}).set_yticks({0, 1, 2, 3});
    char text[160];
    std::snprintf(text, sizeof text, "%s, <i>A</i><sub>m</sub> = %.2f rad: %.1f\u00a0%%",
                  s.at("controlled").get<bool>() ? "controlled" : "uncontrolled", s.at("Am").get<double>(),
                  100.0 * s.at("basin_share").get<double>());
    ax.set_caption(text);
  }
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
