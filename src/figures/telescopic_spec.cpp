#include "figures/telescopic_spec.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <toml++/toml.h>

namespace kneewalk::figures {

TelescopicSetup telescopic_setup(const Spec& spec) {
  TelescopicSetup s;
  if (!spec.has("parameters")) throw std::runtime_error(spec.path() + ": key 'parameters' missing");
  s.path = (std::filesystem::path(spec.path()).parent_path() / spec.text("parameters")).lexically_normal().string();
  toml::table t;
  try {
    t = toml::parse_file(s.path);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(s.path + ": " + std::string(e.description()));
  }
  // Every value is required and nothing else is allowed: a misspelt key would silently be ignored.
  const std::vector<std::string> known{"model.m", "model.mH", "model.l", "model.b1", "model.g", "reference.Am",
                                       "reference.Tset"};
  for (const auto& [table, node] : t) {
    if (!node.is_table()) throw std::runtime_error(s.path + ": unknown key '" + std::string(table.str()) + "'");
    for (const auto& [key, value] : *node.as_table()) {
      const std::string name = std::string(table.str()) + "." + std::string(key.str());
      if (std::find(known.begin(), known.end(), name) == known.end())
        throw std::runtime_error(s.path + ": unknown key '" + name + "'");
    }
  }
  auto get = [&](const char* key) {
    const auto v = t.at_path(key).value<double>();
    if (!v) throw std::runtime_error(s.path + ": key '" + key + "' missing or not a number");
    return *v;
  };
  s.params = {.m = get("model.m"), .mH = get("model.mH"), .l = get("model.l"), .b1 = get("model.b1"), .g = get("model.g")};
  s.ref = {.Am = get("reference.Am"), .Tset = get("reference.Tset")};
  s.params.validate();
  s.ref.validate();
  return s;
}

nlohmann::json to_json(const TelescopicSetup& s) {
  return {{"file", std::filesystem::path(s.path).filename().string()},
          {"model", {{"m", s.params.m}, {"mH", s.params.mH}, {"l", s.params.l}, {"b1", s.params.b1}, {"g", s.params.g}}},
          {"reference", {{"Am", s.ref.Am}, {"Tset", s.ref.Tset}}}};
}

sim::TelescopicWalker telescopic_walker(const TelescopicSetup& s, double tolerance) {
  sim::SimOptions opt;
  opt.scuff_ends_step = false;
  opt.tol.abs = opt.tol.rel = tolerance;
  return sim::TelescopicWalker(s.params, s.ref, opt);
}

analysis::FixedPoint<3> telescopic_gait(const Spec& spec, const sim::TelescopicWalker& w) {
  const auto start = spec.numbers("simulation.start");
  if (start.size() != 3) throw std::runtime_error(spec.path() + ": simulation.start needs th1, dth1, dth2");
  return analysis::newton_fixed_point<3>([&](const Eigen::Vector3d& x) { return sim::telescopic_map(w, x); },
                                         Eigen::Vector3d{start[0], start[1], start[2]});
}

}  // namespace kneewalk::figures
