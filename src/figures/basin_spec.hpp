#pragma once
// The [basin] table of a spec as a basin setup, and a grid's cell size: shared by the basin figures
// (Fig. 15, the 3-D volume, the controlled basin).
#include <cmath>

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

// One grid cell's diagonal in the relative metric: a fixed point whose nearest non-member on
// the grid is farther than this sits inside a black region, not on its edge.
inline double cell_diagonal(const analysis::BasinGrid& g, const analysis::RelativeMetric& m) {
  double d2 = 0.0;
  for (const auto& a : g.axes) {
    const double step = std::abs(a.hi - a.lo) / (a.n - 1) / m.scale[a.coord];
    d2 += step * step;
  }
  return std::sqrt(d2);
}

}  // namespace kneewalk::figures
