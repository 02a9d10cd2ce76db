#pragma once
// The figure tests' scratch directory and the paper figures' datasets, each computed once per
// test process from its real spec (paper/specs/<id>.toml); the extras' at their CI profile.
#include <filesystem>
#include <map>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "compute/figure_data.hpp"
#include "pipeline/figure_registry.hpp"
#include "io/dataset.hpp"

namespace kneewalk::figures::testing {

inline const std::string kSource = KNEEWALK_SOURCE_DIR;

inline const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("kneewalk_figure_tests_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline Spec paper_spec(const std::string& id) { return Spec::load(kSource + "/paper/specs/" + id + ".toml"); }

// Path of the paper figure's dataset, computed on first use.
inline const std::filesystem::path& data_of(const std::string& id) {
  static std::map<std::string, std::filesystem::path> done;
  auto it = done.find(id);
  if (it != done.end()) return it->second;
  pipeline::figure_stages(id).data(paper_spec(id), work_dir().string(), {});
  return done[id] = work_dir() / (id + ".csv");
}

// Directory of an extra's datasets (paper/extra/<id>.toml at its [ci] profile), computed on first use.
inline const std::filesystem::path& extra_data_dir_of(const std::string& id) {
  static std::map<std::string, std::filesystem::path> done;
  auto it = done.find(id);
  if (it != done.end()) return it->second;
  const std::filesystem::path dir = work_dir() / "ci";
  std::filesystem::create_directories(dir);
  pipeline::figure_stages(id).data(Spec::load(kSource + "/paper/extra/" + id + ".toml", Profile::Ci), dir.string(), {});
  return done[id] = dir;
}

inline io::Dataset dataset(const std::string& id) { return io::read_csv(data_of(id).string()); }
inline nlohmann::json sidecar(const std::string& id) { return io::read_sidecar(data_of(id).string()); }

}  // namespace kneewalk::figures::testing
