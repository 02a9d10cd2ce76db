// Fig. 9: reference trajectories of the knee flexion.
#include "draw/figure_render.hpp"

#include <nlohmann/json.hpp>

namespace kneewalk::figures {

void fig09_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 1);
  const nlohmann::json side = io::read_sidecar(path);
  plot::Figure fig = make_figure(spec, 1, 1, side);
  fig.set_panel_labels(plot::PanelLabels::None);
  plot::Axes& ax = fig.add_panel(0, 0);
  const auto t = d.numbers("t");
  const auto deltas = side.at("curves").at("delta").get<std::vector<double>>(),
             tsets = side.at("curves").at("Tset").get<std::vector<double>>();
  const auto styles = spec.texts("plot.line_styles");
  if (styles.size() != deltas.size())
    throw std::runtime_error(spec.path() + ": plot.line_styles needs one style per curve");
  ax.plot(t, d.numbers("optimal"),
          {.color = plot::palette::grey, .width = 1.0, .line = plot::LineStyle::DashDot, .label = "optimal (Fig. 2)"});
  for (std::size_t k = 0; k < deltas.size(); ++k) {
    char label[96];
    std::snprintf(label, sizeof label, "δ = %.1f s, <i>T</i><sub>set</sub> = %.1f s", deltas[k], tsets[k]);
    ax.plot(t, d.numbers("ref" + std::to_string(k)),
            {.color = plot::palette::black, .width = 1.0, .line = line_style(spec, styles[k]), .label = label});
  }
  ax.set_xlabel("Time [s]").set_ylabel("Knee flexion θ<sub>3</sub> − θ<sub>2</sub> [rad]");
  ax.set_xlim(0, spec.number("plot.t_end", 1.4));
  // Head room above the peaks for the legend, so that it covers no curve.
  ax.set_ylim(-0.05, 1.65 * side.at("Am").get<double>());
  ax.legend();  // where it covers no curve
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
