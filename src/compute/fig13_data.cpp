// Fig. 13: parameter study (see paper/specs/fig13.toml and analysis/sweep.hpp).
#include "compute/sweep_data.hpp"

namespace kneewalk::figures {
void fig13_data(const Spec& spec, const std::string& dir, const DataOptions& opt) { sweep_figure_data(spec, dir, opt); }
}  // namespace kneewalk::figures
