#pragma once
// The render half of the figure registry: every figure id with the stage that draws its
// datasets (`kneewalk-draw figure-render`). figure_registry.hpp pairs it with the compute half.
#include <map>
#include <string>

#include "draw/figure_render.hpp"

namespace kneewalk::pipeline {

const std::map<std::string, figures::RenderFn>& render_stages();
// Throws std::runtime_error naming the id and the known ones.
const figures::RenderFn& render_stage(const std::string& id);

}  // namespace kneewalk::pipeline
