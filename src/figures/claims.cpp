#include "figures/claims.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "io/dataset.hpp"

namespace kneewalk::figures {

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::Reproduced: return "reproduced";
    case Verdict::DiffersExplained: return "differs-explained";
    case Verdict::NotReproduced: return "not reproduced";
    case Verdict::NotComputed: return "not computed";
  }
  return "?";
}

namespace {

Verdict verdict_named(const std::string& s, const std::string& where) {
  for (Verdict v : {Verdict::Reproduced, Verdict::DiffersExplained, Verdict::NotReproduced, Verdict::NotComputed})
    if (to_string(v) == s) return v;
  throw std::runtime_error(where + ": unknown verdict '" + s + "'");
}

std::string format(const nlohmann::json& j) {
  std::ostringstream os;
  os.precision(5);
  if (j.is_array()) {
    os << "[";
    for (std::size_t i = 0; i < j.size(); ++i) os << (i ? " " : "") << format(j[i]);
    os << "]";
  } else if (j.is_number()) {
    os << j.get<double>();
  } else {
    os << j.dump();
  }
  return os.str();
}

}  // namespace

std::vector<Claim> load_claims(const std::string& path) {
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(path + ": " + std::string(e.description()));
  }
  const toml::array* arr = t["claims"].as_array();
  if (!arr) throw std::runtime_error(path + ": no [[claims]]");
  std::vector<Claim> out;
  for (const auto& node : *arr) {
    const toml::table* c = node.as_table();
    Claim cl;
    auto str = [&](const char* key, bool required) {
      const auto v = (*c)[key].value<std::string>();
      if (!v && required) throw std::runtime_error(path + ": claim " + cl.id + ": missing '" + key + "'");
      return v.value_or("");
    };
    cl.id = str("id", true);
    cl.where = str("where", true);
    cl.claim = str("claim", true);
    cl.printed = str("printed", true);
    cl.dataset = str("dataset", true);
    cl.field = str("field", true);
    cl.check = str("check", true);
    cl.explanation = str("explanation", false);
    cl.tolerance = (*c)["tolerance"].value<double>().value_or(0.0);
    if (const toml::array* v = (*c)["value"].as_array()) {
      for (const auto& x : *v) cl.value.push_back(x.value<double>().value_or(NAN));
    } else if (const auto x = (*c)["value"].value<double>()) {
      cl.value = {*x};
    }
    cl.expected = verdict_named(str("expected", false).empty() ? "reproduced" : str("expected", false), path + ": " + cl.id);
    const bool numeric = cl.check == "close" || cl.check == "less" || cl.check == "greater";
    if (!numeric && cl.check != "true" && cl.check != "false")
      throw std::runtime_error(path + ": claim " + cl.id + ": unknown check '" + cl.check + "'");
    if (numeric && cl.value.empty()) throw std::runtime_error(path + ": claim " + cl.id + ": needs 'value'");
    out.push_back(std::move(cl));
  }
  return out;
}

ClaimResult evaluate(const Claim& c, const std::string& data_dir) {
  ClaimResult r{c, std::nullopt, "", "", Verdict::NotComputed};
  const std::string data = data_dir + "/" + c.dataset + ".csv";
  if (!std::filesystem::exists(data + ".json")) return r;
  const nlohmann::json side = io::read_sidecar(data);
  const nlohmann::json::json_pointer ptr(c.field);
  if (!side.contains(ptr)) throw std::runtime_error(data + ".json: no field " + c.field + " (claim " + c.id + ")");
  const nlohmann::json ours = side.at(ptr);
  r.ours = ours;
  r.ours_text = format(ours);

  bool ok = false;
  if (ours.is_null()) {
    r.ours_text = "none";  // e.g. no bifurcation found in the range
  } else if (c.check == "true" || c.check == "false") {
    ok = ours.is_boolean() && ours.get<bool>() == (c.check == "true");
  } else {
    std::vector<double> v;
    if (ours.is_array())
      for (const auto& x : ours) v.push_back(x.get<double>());
    else
      v.push_back(ours.get<double>());
    if (c.check == "close") {
      if (v.size() != c.value.size())
        throw std::runtime_error("claim " + c.id + ": " + std::to_string(v.size()) + " values, printed " +
                                 std::to_string(c.value.size()));
      double worst = 0.0;
      for (std::size_t i = 0; i < v.size(); ++i) worst = std::max(worst, std::abs(v[i] - c.value[i]));
      ok = worst <= c.tolerance;
      std::ostringstream os;
      os.precision(2);
      os << std::scientific << worst;
      r.difference = os.str();
    } else {
      ok = true;
      for (double x : v) ok = ok && (c.check == "less" ? x < c.value[0] : x > c.value[0]);
      r.difference = c.check == "less" ? "< " + format(c.value[0]) : "> " + format(c.value[0]);
    }
  }
  r.verdict = ok ? Verdict::Reproduced : (c.explanation.empty() ? Verdict::NotReproduced : Verdict::DiffersExplained);
  return r;
}

}  // namespace kneewalk::figures
