#pragma once
// The [basin] table of a spec as a basin setup: shared by the basin figures (Fig. 15, the 3-D
// volume, the controlled basin).
#include "analysis/basin.hpp"
#include "spec/spec.hpp"

namespace kneewalk::figures {

inline analysis::BasinSetup basin_setup(const Spec& spec) {
  analysis::BasinSetup s;
  s.params = spec.biped();
  s.ref = spec.reference();
  s.basin.max_steps = spec.integer("basin.max_steps", s.basin.max_steps);
  s.basin.capture_tol = spec.number("basin.capture_tol", s.basin.capture_tol);
  s.basin.cycle_tol = spec.number("basin.cycle_tol", s.basin.cycle_tol);
  s.basin.max_period = spec.integer("basin.max_period", s.basin.max_period);
  return s;
}

}  // namespace kneewalk::figures
