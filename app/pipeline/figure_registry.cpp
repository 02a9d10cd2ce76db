#include "pipeline/figure_registry.hpp"

#include "pipeline/figure_table.hpp"
#include "pipeline/stage_lookup.hpp"

namespace kneewalk::pipeline {

const std::map<std::string, FigureStages>& figure_registry() {
  using namespace figures;
#define KNEEWALK_BOTH_COLUMNS(id, compute, render) {id, FigureStages{compute, render}},
  static const std::map<std::string, FigureStages> registry{KNEEWALK_FIGURE_TABLE(KNEEWALK_BOTH_COLUMNS)};
#undef KNEEWALK_BOTH_COLUMNS
  return registry;
}

const FigureStages& figure_stages(const std::string& id) { return find_stage(figure_registry(), id); }

}  // namespace kneewalk::pipeline
