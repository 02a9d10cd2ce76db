#pragma once
// Shared compute stage of the parameter-study figures (Figs. 12–14): the spec's [sweep] table
// -> study::sweep -> <dir>/<id>.csv (+ sidecar with the per-radius summary).
#include <string>

#include "compute/figure_data.hpp"

namespace kneewalk::figures {
void sweep_figure_data(const Spec& spec, const std::string& dir, const DataOptions& opt);
}  // namespace kneewalk::figures
