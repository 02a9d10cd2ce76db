#pragma once
// A representative multi-panel figure that exercises every artist; used by the
// tests, the benchmark and the plot_demo tool.
#include <vector>

#include "geometry/pose.hpp"
#include "plot/figure.hpp"

namespace kneewalk::plot::demo {

// n postures over one step of a kneed walker with semicircular feet
// (leg length 1 m, foot radius 0.1 m), support leg first.
std::vector<WalkerPose> step_poses(int n);

// A w x h basin-of-attraction-like map: three colour classes.
Raster basin_map(int w, int h);

Figure make_figure();

}  // namespace kneewalk::plot::demo
