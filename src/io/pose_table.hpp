#pragma once
// Walker poses as dataset columns, so stick diagrams and animations can be drawn from files.
#include <string>
#include <vector>

#include "io/dataset.hpp"
#include "geometry/pose.hpp"

namespace kneewalk::io {

// t, step, then per leg (0 support, 1 swing): hip, knee, foot centre, foot radius, shank angle.
std::vector<std::string> pose_columns();
std::vector<std::string> pose_cells(const WalkerPose& p);
// Reads the pose columns of every row (point masses are not stored).
std::vector<WalkerPose> read_poses(const Dataset& d);

}  // namespace kneewalk::io
