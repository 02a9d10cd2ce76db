#include "report/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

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

std::string format(const nlohmann::json& j) {
  std::ostringstream os;
  os.precision(5);
  if (j.is_array()) {
    os << "[";
    for (std::size_t i = 0; i < j.size(); ++i) os << (i ? " " : "") << format(j[i]);
    os << "]";
  } else if (j.is_number()) {
    os << j.get<double>();
  } else if (j.is_null()) {
    os << "none";
  } else {
    os << j.dump();
  }
  return os.str();
}

std::vector<Placeholder> placeholders(const std::string& text) {
  static const std::regex form(R"(^(?:([A-Za-z0-9_]+):)?(/[^\s{}|:]*)(?:\|dist (-?\d+(?:\.\d+)?))?(?::\.(\d))?$)");
  std::vector<Placeholder> out;
  for (std::size_t at = 0; at < text.size(); ++at) {
    if (text[at] == '}')
      throw std::invalid_argument("a '}' that closes no placeholder at character " + std::to_string(at));
    if (text[at] != '{') continue;
    const std::size_t close = text.find_first_of("{}", at + 1);
    if (close == std::string::npos || text[close] != '}')
      throw std::invalid_argument("unclosed placeholder '" +
                                  text.substr(at, close == std::string::npos ? close : close - at) + "'");
    const std::string body = text.substr(at + 1, close - at - 1);
    std::smatch m;
    if (!std::regex_match(body, m, form))
      throw std::invalid_argument("malformed placeholder '{" + body +
                                  "}' (expected {[dataset:]/pointer[|dist X][:.N]})");
    Placeholder p{at, close - at + 1, m[1].str(), m[2].str(), std::nullopt, -1};
    if (m[3].matched) p.distance_from = std::stod(m[3].str());
    if (m[4].matched) p.decimals = std::stoi(m[4].str());
    try {
      (void)nlohmann::json::json_pointer(p.pointer);
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument("placeholder '{" + body + "}': " + e.what());
    }
    out.push_back(std::move(p));
    at = close;
  }
  return out;
}

namespace {

Verdict verdict_named(const std::string& s, const std::string& where) {
  for (Verdict v : {Verdict::Reproduced, Verdict::DiffersExplained, Verdict::NotReproduced, Verdict::NotComputed})
    if (to_string(v) == s) return v;
  throw std::runtime_error(where + ": unknown verdict '" + s + "'");
}

std::vector<std::string> strings(const toml::table& t, const char* key) {
  std::vector<std::string> out;
  if (const toml::array* a = t[key].as_array())
    for (const auto& x : *a) out.push_back(x.value<std::string>().value_or(""));
  return out;
}

// A misspelt key would silently drop what it says: every key must be one the loader reads.
void check_keys(const toml::table& t, std::initializer_list<std::string_view> known, const std::string& where) {
  for (const auto& [key, value] : t)
    if (std::find(known.begin(), known.end(), key.str()) == known.end())
      throw std::runtime_error(where + ": unknown key '" + std::string(key.str()) + "'");
}

Claim parse_claim(const toml::table& c, const std::string& path) {
  Claim cl;
  check_keys(c,
             {"id", "where", "claim", "printed", "dataset", "field", "check", "explanation", "tolerance_basis", "kind",
              "tolerance", "value", "expected"},
             path + ": claim " + c["id"].value<std::string>().value_or("?"));
  if (c.contains("tolerance") && !(c["tolerance"].is_number() && std::isfinite(*c["tolerance"].value<double>())))
    throw std::runtime_error(path + ": claim " + c["id"].value<std::string>().value_or("?") +
                             ": tolerance must be a finite number");
  auto str = [&](const char* key, bool required) {
    const auto v = c[key].value<std::string>();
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
  try {
    placeholders(cl.explanation);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": claim " + cl.id + ": explanation: " + e.what());
  }
  cl.tolerance_basis = str("tolerance_basis", false);
  const std::string kind = str("kind", false);
  if (kind == "consistency")
    cl.kind = ClaimKind::Consistency;
  else if (!kind.empty() && kind != "reproduction")
    throw std::runtime_error(path + ": claim " + cl.id + ": kind must be reproduction or consistency, not '" + kind +
                             "'");
  cl.tolerance = c["tolerance"].value<double>().value_or(0.0);
  if (const toml::array* v = c["value"].as_array()) {
    for (const auto& x : *v) {
      if (!x.is_number()) throw std::runtime_error(path + ": claim " + cl.id + ": 'value' must hold numbers");
      cl.value.push_back(*x.value<double>());
    }
  } else if (c.contains("value")) {
    if (!c["value"].is_number()) throw std::runtime_error(path + ": claim " + cl.id + ": 'value' must hold numbers");
    cl.value = {*c["value"].value<double>()};
  }
  const std::string expected = str("expected", false);
  cl.expected = verdict_named(expected.empty() ? "reproduced" : expected, path + ": " + cl.id);
  const bool numeric = cl.check == "close" || cl.check == "close-any" || cl.check == "less" || cl.check == "greater";
  if (!numeric && cl.check != "true" && cl.check != "false")
    throw std::runtime_error(path + ": claim " + cl.id + ": unknown check '" + cl.check + "'");
  if (numeric && cl.value.empty()) throw std::runtime_error(path + ": claim " + cl.id + ": needs 'value'");
  // A tolerance must say where it comes from (grid step, printed digits, a named ambiguity).
  if (cl.check.starts_with("close") && (!(cl.tolerance > 0.0) || cl.tolerance_basis.empty()))
    throw std::runtime_error(path + ": claim " + cl.id +
                             ": a close check needs a positive tolerance and its tolerance_basis");
  if (cl.expected != Verdict::Reproduced && cl.explanation.empty())
    throw std::runtime_error(path + ": claim " + cl.id + ": an expected '" + expected + "' needs an explanation");
  return cl;
}

}  // namespace

ClaimsFile load_claims_file(const std::string& path) {
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(path + ": " + std::string(e.description()));
  }
  check_keys(t, {"claims", "tables", "explanation_literals"}, path);
  const toml::array* arr = t["claims"].as_array();
  if (!arr) throw std::runtime_error(path + ": no [[claims]]");
  ClaimsFile out;
  if (t.contains("explanation_literals")) {
    const toml::array* literals = t["explanation_literals"].as_array();
    if (!literals || !std::all_of(literals->begin(), literals->end(), [](const auto& x) { return x.is_string(); }))
      throw std::runtime_error(path + ": explanation_literals must be an array of strings");
    out.explanation_literals = strings(t, "explanation_literals");
  }
  for (const auto& node : *arr) {
    const toml::table* c = node.as_table();
    if (!c) throw std::runtime_error(path + ": [[claims]] entries must be tables");
    out.claims.push_back(parse_claim(*c, path));
  }
  for (std::size_t i = 0; i < out.claims.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (out.claims[i].id == out.claims[j].id)
        throw std::runtime_error(path + ": claim id " + out.claims[i].id + " repeated");
  if (const toml::array* tabs = t["tables"].as_array())
    for (const auto& node : *tabs) {
      const toml::table* x = node.as_table();
      if (!x) throw std::runtime_error(path + ": [[tables]] entries must be tables");
      check_keys(*x, {"id", "title", "note", "dataset", "field", "columns", "headers"},
                 path + ": table " + (*x)["id"].value<std::string>().value_or("?"));
      ReportTable rt;
      rt.id = (*x)["id"].value<std::string>().value_or("");
      rt.title = (*x)["title"].value<std::string>().value_or("");
      rt.note = (*x)["note"].value<std::string>().value_or("");
      rt.dataset = (*x)["dataset"].value<std::string>().value_or("");
      rt.field = (*x)["field"].value<std::string>().value_or("");
      rt.columns = strings(*x, "columns");
      rt.headers = strings(*x, "headers");
      if (rt.id.empty() || rt.dataset.empty() || rt.field.empty() || rt.columns.empty() ||
          rt.headers.size() != rt.columns.size())
        throw std::runtime_error(path + ": table '" + rt.id +
                                 "' needs id, dataset, field and as many headers as columns");
      out.tables.push_back(std::move(rt));
    }
  return out;
}

std::vector<Claim> load_claims(const std::string& path) { return load_claims_file(path).claims; }

ClaimResult judge(const Claim& c, const nlohmann::json& ours) {
  ClaimResult r{c, ours, format(ours), "", Verdict::NotComputed, c.explanation};
  bool ok = false;
  if (ours.is_null()) {
    // e.g. no bifurcation found in the range, or the range ran to the end of our grid
  } else if (c.check == "true" || c.check == "false") {
    ok = ours.is_boolean() && ours.get<bool>() == (c.check == "true");
  } else {
    std::vector<double> v;
    if (ours.is_array())
      for (const auto& x : ours) v.push_back(x.get<double>());
    else
      v.push_back(ours.get<double>());
    if (c.check == "close-any") {
      // Several readings of one printed value: reproduced when one of them is within tolerance.
      double best = INFINITY;
      for (double x : v) best = std::min(best, std::abs(x - c.value[0]));
      ok = best <= c.tolerance;
      std::ostringstream os;
      os.precision(2);
      os << std::scientific << best << " (closest reading)";
      r.difference = os.str();
    } else if (c.check == "close") {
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

namespace {

// The text with each placeholder replaced by its value, in order.
std::string filled(const std::string& text, const std::vector<Placeholder>& ps,
                   const std::vector<std::string>& values) {
  std::string out;
  std::size_t at = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    out.append(text, at, ps[i].begin - at).append(values[i]);
    at = ps[i].begin + ps[i].length;
  }
  return out.append(text, at);
}

// The explanation as the data reads it; none when a sidecar a placeholder reads is not built.
std::optional<std::string> explanation_from_data(const Claim& c, const std::vector<Placeholder>& ps,
                                                 const std::string& data_dir) {
  std::map<std::string, nlohmann::json> sidecars;
  std::vector<std::string> values;
  for (const Placeholder& p : ps) {
    const std::string data = data_dir + "/" + (p.dataset.empty() ? c.dataset : p.dataset) + ".csv";
    auto side = sidecars.find(data);
    if (side == sidecars.end()) {
      if (!std::filesystem::exists(data + ".json")) return std::nullopt;
      side = sidecars.emplace(data, io::read_sidecar(data)).first;
    }
    const nlohmann::json::json_pointer ptr(p.pointer);
    if (!side->second.contains(ptr) || !side->second.at(ptr).is_number())
      throw std::runtime_error(data + ".json: no number at " + p.pointer + " (explanation of claim " + c.id + ")");
    double v = side->second.at(ptr).get<double>();
    if (p.distance_from) v = std::abs(v - *p.distance_from);
    if (p.decimals < 0) {
      values.push_back(format(v));
    } else {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*f", p.decimals, v);
      values.push_back(buf);
    }
  }
  return filled(c.explanation, ps, values);
}

ClaimResult judge_field(const Claim& c, const std::string& data) {
  const nlohmann::json side = io::read_sidecar(data);
  const nlohmann::json::json_pointer ptr(c.field);
  // An element past the end of an array (e.g. the first of no period doublings) is "none".
  if (!side.contains(ptr) && side.contains(ptr.parent_pointer()) && side.at(ptr.parent_pointer()).is_array())
    return judge(c, nullptr);
  if (!side.contains(ptr)) throw std::runtime_error(data + ".json: no field " + c.field + " (claim " + c.id + ")");
  return judge(c, side.at(ptr));
}

}  // namespace

ClaimResult evaluate(const Claim& c, const std::string& data_dir) {
  const std::string data = data_dir + "/" + c.dataset + ".csv";
  const std::vector<Placeholder> ps = placeholders(c.explanation);
  const std::string unfilled = filled(c.explanation, ps, std::vector<std::string>(ps.size(), "–"));
  if (!std::filesystem::exists(data + ".json"))
    return ClaimResult{c, std::nullopt, "", "", Verdict::NotComputed, unfilled};
  ClaimResult r = judge_field(c, data);
  if (const std::optional<std::string> text = explanation_from_data(c, ps, data_dir)) {
    r.explanation = *text;
  } else {
    r.verdict = Verdict::NotComputed;
    r.explanation = unfilled;
  }
  return r;
}

}  // namespace kneewalk::figures
