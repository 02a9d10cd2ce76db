#include "figures/telescopic_spec.hpp"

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

}  // namespace kneewalk::figures
