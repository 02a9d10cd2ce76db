// Fig. 14: parameter study (see paper/specs/fig14.toml and analysis/sweep.hpp).
#include "compute/sweep_data.hpp"

namespace kneewalk::figures {
void fig14_data(const Spec& spec, const std::string& dir, const DataOptions& opt) { sweep_figure_data(spec, dir, opt); }
}  // namespace kneewalk::figures
