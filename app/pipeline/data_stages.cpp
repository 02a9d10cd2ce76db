#include "pipeline/data_stages.hpp"

#include "pipeline/stage_lookup.hpp"

namespace kneewalk::pipeline {

const std::map<std::string, figures::DataFn>& data_stages() {
  using namespace figures;
  static const std::map<std::string, DataFn> stages{
      {"fig01", fig01_data},
      {"fig02", fig02_data},
      {"fig03", fig03_data},
      {"fig04", fig04_data},
      {"fig05", fig05_data},
      {"fig06", double_pendulum_data},
      {"fig07", double_pendulum_data},
      {"fig08", double_pendulum_data},
      {"fig09", fig09_data},
      {"fig10", fig10_data},
      {"fig11", fig11_data},
      {"fig12", fig12_data},
      {"fig13", fig13_data},
      {"fig14", fig14_data},
      {"fig15", fig15_data},
      {"fig16", fig16_data},
      {"basin3d", basin3d_data},  // paper/extra/basin3d.toml, make basin3d
      {"optimize", optimize_data},  // paper/extra/optimize.toml (make extras)
      {"orbit_am", orbit_data},     // paper/extra/orbit_am.toml
      {"orbit_delta", orbit_data},  // paper/extra/orbit_delta.toml
      {"dfc_region", dfc_region_data},    // paper/extra/dfc_region.toml
      {"dfc_compare", dfc_compare_data},  // paper/extra/dfc_compare.toml
      {"dfc_basin", dfc_basin_data},      // paper/extra/dfc_basin.toml
      {"gsn", gsn_data},    // paper/extra/gsn.toml
      {"mfpt", mfpt_data},  // paper/extra/mfpt.toml
      {"speed_radius", speed_radius_data},  // paper/extra/speed_radius.toml
  };
  return stages;
}

const figures::DataFn& data_stage(const std::string& id) { return find_stage(data_stages(), id); }

}  // namespace kneewalk::pipeline
