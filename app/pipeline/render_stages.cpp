#include "pipeline/render_stages.hpp"

#include "pipeline/stage_lookup.hpp"

namespace kneewalk::pipeline {

const std::map<std::string, figures::RenderFn>& render_stages() {
  using namespace figures;
  static const std::map<std::string, RenderFn> stages{
      {"fig01", schematic_render},
      {"fig02", fig02_render},
      {"fig03", schematic_render},
      {"fig04", fig04_render},
      {"fig05", schematic_render},
      {"fig06", double_pendulum_render},
      {"fig07", double_pendulum_render},
      {"fig08", double_pendulum_render},
      {"fig09", fig09_render},
      {"fig10", fig10_render},
      {"fig11", fig11_render},
      {"fig12", fig12_render},
      {"fig13", fig13_render},
      {"fig14", fig14_render},
      {"fig15", fig15_render},
      {"fig16", schematic_render},
      {"basin3d", basin3d_render},  // paper/extra/basin3d.toml, make basin3d
      {"optimize", optimize_render},  // paper/extra/optimize.toml (make extras)
      {"orbit_am", orbit_render},     // paper/extra/orbit_am.toml
      {"orbit_delta", orbit_render},  // paper/extra/orbit_delta.toml
      {"dfc_region", dfc_region_render},    // paper/extra/dfc_region.toml
      {"dfc_compare", dfc_compare_render},  // paper/extra/dfc_compare.toml
      {"dfc_basin", dfc_basin_render},      // paper/extra/dfc_basin.toml
      {"gsn", gsn_render},    // paper/extra/gsn.toml
      {"mfpt", mfpt_render},  // paper/extra/mfpt.toml
      {"speed_radius", speed_radius_render},  // paper/extra/speed_radius.toml
  };
  return stages;
}

const figures::RenderFn& render_stage(const std::string& id) { return find_stage(render_stages(), id); }

}  // namespace kneewalk::pipeline
