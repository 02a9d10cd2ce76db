#include "io/pose_table.hpp"

#include <algorithm>
#include <stdexcept>
#include <nlohmann/json.hpp>

namespace kneewalk::io {

namespace {
const char* const kLegFields[] = {"hip_x", "hip_z", "knee_x", "knee_z", "foot_x", "foot_z", "foot_r", "shank"};
const char* const kMassFields[] = {"x", "z", "m"};
const char* const kTraces[] = {"actuated", "energy", "effort"};

std::string mass_column(std::size_t k, const char* field) { return "mass" + std::to_string(k) + "_" + field; }

// Point masses stored in `d`: mass0_x, mass1_x, ... up to the first index that is absent.
std::size_t mass_count(const Dataset& d) {
  const auto& c = d.columns();
  std::size_t n = 0;
  while (std::find(c.begin(), c.end(), mass_column(n, "x")) != c.end()) ++n;
  return n;
}
}  // namespace

std::vector<std::string> pose_columns() {
  std::vector<std::string> c{"t", "step"};
  for (int leg = 0; leg < 2; ++leg)
    for (const char* f : kLegFields) c.push_back("leg" + std::to_string(leg) + "_" + f);
  return c;
}

std::vector<std::string> pose_cells(const WalkerPose& p) {
  std::vector<std::string> c{number(p.t), std::to_string(p.step)};
  for (const LegPose& l : p.legs)
    for (double v :
         {l.hip.x, l.hip.z, l.knee.x, l.knee.z, l.foot_centre.x, l.foot_centre.z, l.foot_radius, l.shank_angle})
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
  for (std::size_t k = 0, n = mass_count(d); k < n; ++k) {
    const auto x = d.numbers(mass_column(k, "x")), z = d.numbers(mass_column(k, "z")),
               m = d.numbers(mass_column(k, "m"));
    for (std::size_t r = 0; r < d.rows(); ++r) out[r].masses.push_back({{x[r], z[r]}, m[r]});
  }
  return out;
}

Dataset animation_table(const std::vector<AnimationSample>& frames) {
  std::size_t masses = 0;
  for (const AnimationSample& f : frames) masses = std::max(masses, f.pose.masses.size());
  std::vector<std::string> columns = pose_columns();
  for (std::size_t k = 0; k < masses; ++k)
    for (const char* f : kMassFields) columns.push_back(mass_column(k, f));
  columns.insert(columns.end(), std::begin(kTraces), std::end(kTraces));
  Dataset d(std::move(columns));
  for (const AnimationSample& f : frames) {
    std::vector<std::string> row = pose_cells(f.pose);
    for (std::size_t k = 0; k < masses; ++k) {
      const PointMass m = k < f.pose.masses.size() ? f.pose.masses[k] : PointMass{};
      for (double v : {m.pos.x, m.pos.z, m.mass}) row.push_back(number(v));
    }
    for (double v : {f.actuated, f.energy, f.effort}) row.push_back(number(v));
    d.add_row(std::move(row));
  }
  return d;
}

std::vector<AnimationSample> read_animation(const Dataset& d) {
  std::vector<WalkerPose> poses = read_poses(d);
  const auto actuated = d.numbers("actuated"), energy = d.numbers("energy"), effort = d.numbers("effort");
  std::vector<AnimationSample> out(poses.size());
  for (std::size_t r = 0; r < out.size(); ++r) {
    out[r].pose = std::move(poses[r]);
    out[r].actuated = actuated[r];
    out[r].energy = energy[r];
    out[r].effort = effort[r];
  }
  return out;
}

nlohmann::json to_json(const TraceLabels& l) {
  return {{"actuated", l.actuated},
          {"actuated_format", l.actuated_format},
          {"effort", l.effort},
          {"effort_format", l.effort_format}};
}

TraceLabels trace_labels(const nlohmann::json& j) {
  auto text = [&](const char* key) {
    if (!j.is_object() || !j.contains(key) || !j[key].is_string())
      throw std::runtime_error(std::string("animation sidecar: traces.") + key + " is missing or not a string");
    return j[key].get<std::string>();
  };
  return {text("actuated"), text("actuated_format"), text("effort"), text("effort_format")};
}

}  // namespace kneewalk::io
