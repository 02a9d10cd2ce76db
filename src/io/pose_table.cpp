#include "io/pose_table.hpp"

namespace kneewalk::io {

namespace {
const char* const kLegFields[] = {"hip_x", "hip_z", "knee_x", "knee_z", "foot_x", "foot_z", "foot_r", "shank"};
}

std::vector<std::string> pose_columns() {
  std::vector<std::string> c{"t", "step"};
  for (int leg = 0; leg < 2; ++leg)
    for (const char* f : kLegFields) c.push_back("leg" + std::to_string(leg) + "_" + f);
  return c;
}

std::vector<std::string> pose_cells(const WalkerPose& p) {
  std::vector<std::string> c{number(p.t), std::to_string(p.step)};
  for (const LegPose& l : p.legs)
    for (double v : {l.hip.x, l.hip.z, l.knee.x, l.knee.z, l.foot_centre.x, l.foot_centre.z, l.foot_radius, l.shank_angle})
      c.push_back(number(v));
  return c;
}

std::vector<WalkerPose> read_poses(const Dataset& d) {
  const auto t = d.numbers("t"), step = d.numbers("step");
  std::vector<WalkerPose> out(d.rows());
  for (int leg = 0; leg < 2; ++leg) {
    std::vector<std::vector<double>> col;
    for (const char* f : kLegFields) col.push_back(d.numbers("leg" + std::to_string(leg) + "_" + f));
    for (std::size_t r = 0; r < d.rows(); ++r) {
      LegPose& l = out[r].legs[leg];
      l = {{col[0][r], col[1][r]}, {col[2][r], col[3][r]}, {col[4][r], col[5][r]}, col[6][r], col[7][r], leg == 0};
    }
  }
  for (std::size_t r = 0; r < d.rows(); ++r) {
    out[r].t = t[r];
    out[r].step = static_cast<int>(step[r]);
  }
  return out;
}

}  // namespace kneewalk::io
