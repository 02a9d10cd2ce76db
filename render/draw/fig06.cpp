// Figs. 6–8: the double pendulum's energy and the length of its virtual telescopic pendulum.
#include <nlohmann/json.hpp>

#include "draw/figure_render.hpp"

namespace kneewalk::figures {

void double_pendulum_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 2);
  const nlohmann::json side = io::read_sidecar(path);
  plot::Figure fig = make_figure(spec, 1, 1, side);
  fig.set_panel_labels(plot::PanelLabels::None);
  plot::Axes& ax = fig.add_panel(0, 0);
  const auto t = d.numbers("t");
  const bool distance = spec.id() == "fig08";
  ax.plot(t, d.numbers(distance ? "pivot_to_com" : "energy"), {.color = plot::palette::black, .width = 1.0});
  ax.axvline(side.at("reference").at("Tset").get<double>(),
             {.color = plot::palette::grey, .width = 0.6, .line = plot::LineStyle::Dotted});
  ax.set_xlabel("Time [s]").set_ylabel(distance ? "Pivot – centre of mass [m]" : "Total mechanical energy [J]");
  ax.set_xlim(t.front(), t.back());
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
