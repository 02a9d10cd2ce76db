#pragma once
// The telescopic-leg biped's assumed parameters (paper/telescopic.toml), named by a figure spec's
// `parameters` key relative to the spec, so that one file holds them.
#include <string>

#include "figures/spec.hpp"
#include "model/telescopic_biped.hpp"

namespace kneewalk::figures {

struct TelescopicSetup {
  std::string path;  // the parameter file as resolved
  TelescopicParams params;
  TelescopicReference ref;
};

// Every value must be in the file ([model] l, m, mH, b1, g; [reference] Am, Tset): no silent
// defaults. Throws std::runtime_error naming the file and key, ParameterError on bad values.
TelescopicSetup telescopic_setup(const Spec& spec);

}  // namespace kneewalk::figures
