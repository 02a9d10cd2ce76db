// Fig. 14: parameter study (see paper/figures/fig14.toml and analysis/sweep.hpp).
#include "figures/sweep_data.hpp"

namespace kneewalk::figures {
void fig14_data(const Spec& spec, const std::string& dir, const DataOptions& opt) { sweep_figure_data(spec, dir, opt); }
}  // namespace kneewalk::figures
