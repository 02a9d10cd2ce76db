// Fig. 15: basin of attraction, three slices (black = basin, white circle = fixed point), and
// fig15_classes: the same data coloured by why the other initial conditions fail.
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "draw/basin_plot.hpp"
#include "draw/figure_render.hpp"

namespace kneewalk::figures {

namespace {

// One slice's panel: raster, fixed point, axes as in the paper.
void slice_panel(plot::Axes& ax, const BasinRaster& r, const nlohmann::json& fp, bool classes) {
  const plot::Raster img = classes ? r.classes() : r.membership();
  draw_slice(ax, r, img, fp);
  auto ticks = [](const PlotAxis& a) {
    return a.coord == 0 ? std::vector<double>{0, 0.1, 0.2, 0.3, 0.4} : std::vector<double>{0, 1, 2, 3};
  };
  ax.set_xticks(ticks(r.x_axis)).set_yticks(ticks(r.y_axis));
}

void draw(const Spec& spec, const io::Dataset& d, const nlohmann::json& side, const std::string& out_base,
          bool classes) {
  const nlohmann::json& fp = side.at("fixed_point").at("section");
  plot::Figure fig = make_figure(spec, 1, classes ? 4 : 3, side);
  // The legend panel must not be labelled "(d)": the coloured version names its slices in titles.
  fig.set_panel_labels(classes ? plot::PanelLabels::None : plot::PanelLabels::Caption);
  if (classes) fig.set_width_ratios({1, 1, 1, 0.8});
  std::array<std::size_t, kBasinClassCountR> seen{};
  for (const auto& g : side.at("grids")) {
    const BasinRaster r(d, g);
    plot::Axes& ax = fig.add_panel(0, static_cast<int>(&g - &side.at("grids")[0]));
    slice_panel(ax, r, fp, classes);
    if (classes)
      ax.set_title("<b>(" + g.at("name").get<std::string>() + ")</b> " + r.caption(fp));
    else
      ax.set_caption(r.caption(fp));
    for (std::size_t k = 0; k < seen.size(); ++k) seen[k] += r.count(static_cast<int>(k));
  }
  if (classes) {  // a legend panel of the classes present
    plot::Axes& leg = fig.add_panel(0, 3);
    leg.show_xaxis(false).show_yaxis(false).set_frame(plot::Frame::None);
    leg.set_xlim(0, 1).set_ylim(0, 1);
    for (std::size_t k = 0; k < seen.size(); ++k) {
      if (!seen[k]) continue;
      const std::vector<double> px{5, 6, 6}, py{5, 5, 6};  // outside the limits: a legend swatch only
      leg.polygon(px, py,
                  {.color = class_color(static_cast<int>(k)),
                   .opacity = 1.0,
                   .edge = plot::palette::grey,
                   .edge_width = 0.3,
                   .label = class_label(static_cast<int>(k))});
    }
    const std::vector<double> fx{5}, fy{5};
    leg.scatter(fx, fy,
                {.color = plot::palette::black,
                 .width = 1.0,
                 .line = plot::LineStyle::None,
                 .marker = plot::Marker::Circle,
                 .marker_size = 5.0,
                 .marker_filled = false,
                 .label = "fixed point"});
    leg.legend(plot::LegendLoc::UpperLeft);
  }
  save_all(fig, out_base);
}

}  // namespace

void fig15_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 1);
  const nlohmann::json side = io::read_sidecar(path);
  draw(spec, d, side, out_base, false);
  // The coloured rendering beside it: figures/fig15_classes.{png,pdf,svg}.
  const std::filesystem::path base(out_base);
  draw(spec, d, side, (base.parent_path() / (base.filename().string() + "_classes")).string(), true);
}

}  // namespace kneewalk::figures
