#pragma once
// The telescopic-leg biped's gait (Figs. 3–4): the fixed point of its Poincaré map on the
// post-impact section (θ1, θ̇1, θ̇2), beside the kneed biped's (analysis/gait.hpp).
#include <Eigen/Dense>

#include "analysis/fixed_point.hpp"
#include "sim/telescopic_walker.hpp"

namespace kneewalk::analysis {

// Newton from `guess` on sim::telescopic_map, its Jacobian by Richardson central differences
// (the telescopic walker has no variational equations); check `converged`.
FixedPoint<3> find_telescopic_gait(const sim::TelescopicWalker& w, const Eigen::Vector3d& guess,
                                   const NewtonOptions& opt = {});

}  // namespace kneewalk::analysis
