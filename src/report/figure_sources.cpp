#include "report/figure_sources.hpp"

#include <algorithm>

namespace kneewalk::figures {

// The report library sees neither the pipeline nor the renderers, so the files are named here;
// tests/report checks every row against the registry's functions and the files on disk.
const std::vector<FigureSources>& figure_sources() {
  static const std::vector<FigureSources> table{
      {"basin3d", "src/figures/basin3d_data.cpp", "render/figures/basin3d.cpp"},
      {"dfc_basin", "src/figures/dfc_basin_data.cpp", "render/figures/dfc_basin.cpp"},
      {"dfc_compare", "src/figures/dfc_compare_data.cpp", "render/figures/dfc.cpp"},
      {"dfc_region", "src/figures/dfc_region_data.cpp", "render/figures/dfc.cpp"},
      {"fig01", "src/figures/schematic_data.cpp", "render/figures/schematic.cpp"},
      {"fig02", "src/figures/fig02_data.cpp", "render/figures/fig02.cpp"},
      {"fig03", "src/figures/schematic_data.cpp", "render/figures/schematic.cpp"},
      {"fig04", "src/figures/fig04_data.cpp", "render/figures/fig04.cpp"},
      {"fig05", "src/figures/schematic_data.cpp", "render/figures/schematic.cpp"},
      {"fig06", "src/figures/fig06_data.cpp", "render/figures/fig06.cpp"},
      {"fig07", "src/figures/fig06_data.cpp", "render/figures/fig06.cpp"},
      {"fig08", "src/figures/fig06_data.cpp", "render/figures/fig06.cpp"},
      {"fig09", "src/figures/fig09_data.cpp", "render/figures/fig09.cpp"},
      {"fig10", "src/figures/fig10_data.cpp", "render/figures/fig10.cpp"},
      {"fig11", "src/figures/fig10_data.cpp", "render/figures/fig10.cpp"},
      {"fig12", "src/figures/fig12_data.cpp", "render/figures/sweep_render.cpp"},
      {"fig13", "src/figures/fig13_data.cpp", "render/figures/sweep_render.cpp"},
      {"fig14", "src/figures/fig14_data.cpp", "render/figures/sweep_render.cpp"},
      {"fig15", "src/figures/fig15_data.cpp", "render/figures/fig15.cpp"},
      {"fig16", "src/figures/schematic_data.cpp", "render/figures/schematic.cpp"},
      {"gsn", "src/figures/terrain_data.cpp", "render/figures/terrain.cpp"},
      {"mfpt", "src/figures/terrain_data.cpp", "render/figures/terrain.cpp"},
      {"optimize", "src/figures/optimize_data.cpp", "render/figures/optimize.cpp"},
      {"orbit_am", "src/figures/orbit_data.cpp", "render/figures/orbit.cpp"},
      {"orbit_delta", "src/figures/orbit_data.cpp", "render/figures/orbit.cpp"},
      {"speed_radius", "src/figures/speed_radius_data.cpp", "render/figures/speed_radius.cpp"},
  };
  return table;
}

const FigureSources* figure_sources(const std::string& id) {
  const auto& t = figure_sources();
  const auto it = std::find_if(t.begin(), t.end(), [&](const FigureSources& s) { return s.id == id; });
  return it == t.end() ? nullptr : &*it;
}

}  // namespace kneewalk::figures
