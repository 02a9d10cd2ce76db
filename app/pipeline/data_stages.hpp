#pragma once
// The compute half of the figure registry: every figure id with the stage that writes its
// datasets. It links the compute layers only, so `kneewalk` (physics, no drawing stack) can
// run `figure-data`. figure_registry.hpp pairs it with the render half and checks they agree.
#include <map>
#include <string>

#include "compute/figure_data.hpp"

namespace kneewalk::pipeline {

// By spec id: paper/specs/<id>.toml, and the studies of paper/extra/.
const std::map<std::string, figures::DataFn>& data_stages();
// Throws std::runtime_error naming the id and the known ones.
const figures::DataFn& data_stage(const std::string& id);

}  // namespace kneewalk::pipeline
