#include "pipeline/data_stages.hpp"

#include "pipeline/figure_table.hpp"
#include "pipeline/stage_lookup.hpp"

namespace kneewalk::pipeline {

const std::map<std::string, figures::DataFn>& data_stages() {
  using namespace figures;
#define KNEEWALK_COMPUTE_COLUMN(id, compute, render) {id, compute},
  static const std::map<std::string, DataFn> stages{KNEEWALK_FIGURE_TABLE(KNEEWALK_COMPUTE_COLUMN)};
#undef KNEEWALK_COMPUTE_COLUMN
  return stages;
}

const figures::DataFn& data_stage(const std::string& id) { return find_stage(data_stages(), id); }

}  // namespace kneewalk::pipeline
