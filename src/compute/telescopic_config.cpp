#include "compute/telescopic_config.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <toml++/toml.h>

#include "model/fields.hpp"

namespace kneewalk::figures {

study::telescopic::Setup telescopic_setup(const Spec& spec) {
  study::telescopic::Setup s;
  if (!spec.has("parameters")) throw std::runtime_error(spec.path() + ": key 'parameters' missing");
  s.path = (std::filesystem::path(spec.path()).parent_path() / spec.text("parameters")).lexically_normal().string();
  toml::table t;
  try {
    t = toml::parse_file(s.path);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(s.path + ": " + std::string(e.description()));
  }
  // Every value is required and nothing else is allowed: a misspelt key would silently be ignored.
  std::vector<std::string> known;
  auto get = [&](const std::string& key, const kneewalk::ValueDomain& range) {
    known.push_back(key);
    const auto v = t.at_path(key).value<double>();
    if (!v || !t.at_path(key).is_number())
      throw std::runtime_error(s.path + ": key '" + key + "' missing or not a number");
    if (!range.contains(*v))
      throw std::runtime_error(s.path + ": key '" + key + "': " + format_number(*v) + " must be " + range.describe());
    return *v;
  };
  for (const auto& f : telescopic_fields()) s.params.*f.member = get(std::string("model.") + f.name, f.range);
  for (const auto& f : telescopic_reference_fields())
    s.ref.*f.member = get(std::string("reference.") + f.name, f.range);
  for (const auto& [table, node] : t) {
    if (!node.is_table()) throw std::runtime_error(s.path + ": unknown key '" + std::string(table.str()) + "'");
    for (const auto& [key, value] : *node.as_table()) {
      const std::string name = std::string(table.str()) + "." + std::string(key.str());
      if (std::find(known.begin(), known.end(), name) == known.end())
        throw std::runtime_error(s.path + ": unknown key '" + name + "'");
    }
  }
  try {
    s.params.validate();
    s.ref.validate();
  } catch (const ParameterError& e) {
    throw std::runtime_error(s.path + ": " + e.what());
  }
  if (!(s.ref.Am < s.params.b1))
    throw std::runtime_error(s.path + ": key 'reference.Am': " + format_number(s.ref.Am) +
                             " must stay below model.b1 = " + format_number(s.params.b1) +
                             " (the mass would pass the hip)");
  return s;
}

study::telescopic::Config telescopic_config(const Spec& spec) {
  study::telescopic::Config c;
  c.setup = telescopic_setup(spec);
  c.source = spec.path();
  if (spec.has("simulation.start")) {
    const auto start = spec.numbers("simulation.start");
    if (start.size() == 3) c.start = Vec3{start[0], start[1], start[2]};
  }
  return c;
}

}  // namespace kneewalk::figures
