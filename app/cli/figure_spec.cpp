#include "cli/figure_spec.hpp"

#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cli/paths.hpp"
#include "io/atomic_file.hpp"

namespace kneewalk::cli {

figures::Spec load_figure_spec(const std::string& id, const std::string& path, bool ci) {
  std::string file = path;
  if (file.empty()) {                                    // the project's own, whatever the working directory
    file = project_file("paper/specs/" + id + ".toml");  // the error names the paper's place
    const std::string extra = project_file("paper/extra/" + id + ".toml");
    if (!std::filesystem::exists(file) && std::filesystem::exists(extra)) file = extra;
    // Neither exists: the id is what was mistyped (a usage error), not a file that failed.
    if (!std::filesystem::exists(file))
      throw std::invalid_argument("unknown figure '" + id + "': no paper/specs/" + id + ".toml or paper/extra/" + id +
                                  ".toml in the project");
  }
  figures::Spec s = figures::Spec::load(file, ci ? figures::Profile::Ci : figures::Profile::Full);
  if (s.id() != id) throw std::runtime_error(file + ": id is '" + s.id() + "', expected '" + id + "'");
  return s;
}

void record_time(const std::string& path, const char* key, std::chrono::steady_clock::time_point t0,
                 const figures::Spec& spec) {
  nlohmann::json t{{key, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
  if (spec.profile() == figures::Profile::Ci) t["profile"] = "ci";
  io::write_file_atomic(path, t.dump() + "\n");
}

}  // namespace kneewalk::cli
