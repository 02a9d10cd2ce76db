#pragma once
// Where each figure comes from in the source tree: the compute stage that writes its datasets and
// the render stage that draws them (app/pipeline/data_stages.cpp and render_stages.cpp pair each
// id with a function; this table names the file that defines it). The report links a figure's
// caption to both, so a reader goes from the picture to the code in one click.
#include <string>
#include <vector>

namespace kneewalk::figures {

struct FigureSources {
  std::string id;
  std::string compute;  // relative to the repository, e.g. src/figures/fig10_data.cpp
  std::string render;   // e.g. render/figures/fig10.cpp
};

// Every id of the figure registry, in id order.
const std::vector<FigureSources>& figure_sources();
// Null for an id the table does not know (a spec the registry has no stage for).
const FigureSources* figure_sources(const std::string& id);

}  // namespace kneewalk::figures
