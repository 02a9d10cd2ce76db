#include "analysis/telescopic_gait.hpp"

namespace kneewalk::analysis {

FixedPoint<3> find_telescopic_gait(const sim::TelescopicWalker& w, const Eigen::Vector3d& guess,
                                   const NewtonOptions& opt) {
  return newton_fixed_point<3>([&](const Eigen::Vector3d& x) { return sim::telescopic_map(w, x); }, guess, opt);
}

}  // namespace kneewalk::analysis
