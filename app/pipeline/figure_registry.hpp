#pragma once
// The figure registry whole: every figure id with the compute stage that writes its datasets
// and the render stage that draws them, both columns of figure_table.hpp (data_stages.hpp keeps
// the first for `kneewalk`, render_stages.hpp the second for `kneewalk-draw`). The image tests
// read it; it sits above both halves (it links the compute layers and the renderers).
#include <map>
#include <string>

#include "compute/figure_data.hpp"
#include "draw/figure_render.hpp"

namespace kneewalk::pipeline {

struct FigureStages {
  figures::DataFn data;
  figures::RenderFn render;
};

// By spec id: paper/specs/<id>.toml, and the extras of paper/extra/.
const std::map<std::string, FigureStages>& figure_registry();
// Throws std::runtime_error naming the id and the known ones.
const FigureStages& figure_stages(const std::string& id);

}  // namespace kneewalk::pipeline
