#include "figures/spec.hpp"

#include <stdexcept>

namespace kneewalk::figures {

Spec Spec::load(const std::string& path) {
  Spec s;
  s.path_ = path;
  try {
    s.table_ = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(path + ": " + std::string(e.description()));
  }
  s.id_ = s.text("id");
  if (s.id_.empty()) s.fail("id", "missing");
  return s;
}

toml::node_view<const toml::node> Spec::at(const std::string& key) const {
  return table_.at_path(key);
}

void Spec::fail(const std::string& key, const std::string& what) const {
  throw std::runtime_error(path_ + ": key '" + key + "': " + what);
}

bool Spec::has(const std::string& key) const { return static_cast<bool>(at(key)); }

double Spec::number(const std::string& key) const {
  const auto v = at(key).value<double>();
  if (!v) fail(key, has(key) ? "not a number" : "missing");
  return *v;
}

double Spec::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

int Spec::integer(const std::string& key, int fallback) const {
  if (!has(key)) return fallback;
  const auto v = at(key).value<int64_t>();
  if (!v) fail(key, "not an integer");
  return static_cast<int>(*v);
}

std::string Spec::text(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  const auto v = at(key).value<std::string>();
  if (!v) fail(key, "not a string");
  return *v;
}

std::vector<double> Spec::numbers(const std::string& key) const {
  const toml::array* arr = at(key).as_array();
  if (!arr) fail(key, has(key) ? "not an array" : "missing");
  std::vector<double> out;
  for (const auto& n : *arr) {
    const auto v = n.value<double>();
    if (!v) fail(key, "array holds a non-number");
    out.push_back(*v);
  }
  return out;
}

std::vector<std::string> Spec::texts(const std::string& key) const {
  const toml::array* arr = at(key).as_array();
  if (!arr) fail(key, has(key) ? "not an array" : "missing");
  std::vector<std::string> out;
  for (const auto& n : *arr) {
    const auto v = n.value<std::string>();
    if (!v) fail(key, "array holds a non-string");
    out.push_back(*v);
  }
  return out;
}

BipedParams Spec::biped() const {
  BipedParams p;
  const std::pair<const char*, double*> fields[] = {{"m2", &p.m2}, {"m3", &p.m3}, {"mH", &p.mH},
                                                    {"a2", &p.a2}, {"a3", &p.a3}, {"r2", &p.r2},
                                                    {"r3", &p.r3}, {"l", &p.l},   {"R", &p.R},
                                                    {"g", &p.g}};
  for (auto [name, field] : fields) *field = number(std::string("model.") + name, *field);
  p.validate();
  return p;
}

ReferenceParams Spec::reference() const {
  ReferenceParams r;
  r.Am = number("reference.Am", r.Am);
  r.Tset = number("reference.Tset", r.Tset);
  r.delta = number("reference.delta", r.delta);
  r.validate();
  return r;
}

}  // namespace kneewalk::figures
