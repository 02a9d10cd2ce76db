#include "pipeline/figure_registry.hpp"

#include <stdexcept>

#include "pipeline/data_stages.hpp"
#include "pipeline/render_stages.hpp"
#include "pipeline/stage_lookup.hpp"

namespace kneewalk::pipeline {

const std::map<std::string, FigureStages>& figure_registry() {
  static const std::map<std::string, FigureStages> registry = [] {
    std::map<std::string, FigureStages> r;
    for (const auto& [id, data] : data_stages()) {
      const auto render = render_stages().find(id);
      if (render == render_stages().end()) throw std::logic_error("figure '" + id + "' has a compute stage and no render stage");
      r.emplace(id, FigureStages{data, render->second});
    }
    for (const auto& [id, render] : render_stages())
      if (!r.count(id)) throw std::logic_error("figure '" + id + "' has a render stage and no compute stage");
    return r;
  }();
  return registry;
}

const FigureStages& figure_stages(const std::string& id) { return find_stage(figure_registry(), id); }

}  // namespace kneewalk::pipeline
