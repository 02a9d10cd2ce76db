#include "pipeline/figure_registry.hpp"

#include <stdexcept>

namespace kneewalk::pipeline {

const std::map<std::string, FigureStages>& figure_registry() {
  using namespace figures;
  static const std::map<std::string, FigureStages> registry{
      {"fig01", {fig01_data, schematic_render}},
      {"fig02", {fig02_data, fig02_render}},
      {"fig03", {fig03_data, schematic_render}},
      {"fig04", {fig04_data, fig04_render}},
      {"fig05", {fig05_data, schematic_render}},
      {"fig06", {double_pendulum_data, double_pendulum_render}},
      {"fig07", {double_pendulum_data, double_pendulum_render}},
      {"fig08", {double_pendulum_data, double_pendulum_render}},
      {"fig09", {fig09_data, fig09_render}},
      {"fig10", {fig10_data, fig10_render}},
      {"fig11", {fig11_data, fig11_render}},
      {"fig12", {fig12_data, fig12_render}},
      {"fig13", {fig13_data, fig13_render}},
      {"fig14", {fig14_data, fig14_render}},
      {"fig15", {fig15_data, fig15_render}},
      {"fig16", {fig16_data, schematic_render}},
      {"basin3d", {basin3d_data, basin3d_render}},  // paper/extra/basin3d.toml, make basin3d
      {"gsn", {gsn_data, gsn_render}},    // paper/extra/gsn.toml (issue 16)
      {"mfpt", {mfpt_data, mfpt_render}},  // paper/extra/mfpt.toml (issue 16)
  };
  return registry;
}

const FigureStages& figure_stages(const std::string& id) {
  const auto& r = figure_registry();
  if (const auto it = r.find(id); it != r.end()) return it->second;
  std::string known;
  for (const auto& [k, v] : r) known += (known.empty() ? "" : ", ") + k;
  throw std::runtime_error("unknown figure '" + id + "' (known: " + known + ")");
}

}  // namespace kneewalk::pipeline
