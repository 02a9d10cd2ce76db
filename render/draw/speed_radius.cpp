// Beyond the paper: walking speed and specific resistance against the foot radius, from the
// dataset of src/compute/speed_radius_data.cpp.
#include <nlohmann/json.hpp>

#include "draw/figure_render.hpp"
#include "io/dataset.hpp"

namespace kneewalk::figures {

void speed_radius_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 2);
  const nlohmann::json side = io::read_sidecar(path);
  const auto R = d.numbers("R");
  plot::Figure fig = make_figure(spec, 1, 2, side);
  const plot::SeriesStyle style{
      .color = plot::palette::blue, .width = 0.8, .marker = plot::Marker::Circle, .marker_size = 1.4};
  plot::Axes& speed = fig.add_panel(0, 0);
  speed.plot(R, d.numbers("speed"), style);
  speed.axvline(side.at("model").at("R").get<double>(),
                {.color = plot::palette::black, .width = 0.5, .line = plot::LineStyle::Dotted});
  speed.set_xlabel("Foot radius <i>R</i> [m]").set_ylabel("Walking speed <i>V̄</i> [m/s]");
  plot::Axes& mu = fig.add_panel(0, 1);
  mu.plot(R, d.numbers("specific_resistance"), style);
  mu.set_xlabel("Foot radius <i>R</i> [m]").set_ylabel("Specific resistance <i>μ</i>");
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
