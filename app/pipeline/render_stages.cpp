#include "pipeline/render_stages.hpp"

#include "pipeline/figure_table.hpp"
#include "pipeline/stage_lookup.hpp"

namespace kneewalk::pipeline {

const std::map<std::string, figures::RenderFn>& render_stages() {
  using namespace figures;
#define KNEEWALK_RENDER_COLUMN(id, compute, render) {id, render},
  static const std::map<std::string, RenderFn> stages{KNEEWALK_FIGURE_TABLE(KNEEWALK_RENDER_COLUMN)};
#undef KNEEWALK_RENDER_COLUMN
  return stages;
}

const figures::RenderFn& render_stage(const std::string& id) { return find_stage(render_stages(), id); }

}  // namespace kneewalk::pipeline
