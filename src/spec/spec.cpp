#include "spec/spec.hpp"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include "model/fields.hpp"
#include "spec/knee_table_file.hpp"

namespace kneewalk::figures {

namespace {

// --- the schema: every key a spec may hold, its type and its valid values ---------------------
enum class Kind { Number, Count, Text, Numbers, Texts };
struct Key {
  std::string name;
  Kind kind;
  ValueDomain range{};                 // numbers and each element of a number array
  std::vector<std::string> choices{};  // texts: the allowed values (empty: any)
};
using Table = std::vector<Key>;

const ValueDomain kAny{};
const ValueDomain kPositive = ValueDomain::positive();
ValueDomain up_to(double hi) { return {.lo = 0.0, .hi = hi, .lo_open = true}; }
const std::vector<std::string> kLineStyles{"solid", "dashed", "dashdot", "dotted"};
// Samples a compute stage may write per curve (t_end / dt, t_end × rate): beyond this the
// dataset would not fit in memory.
constexpr double kMaxSamples = 1e7;

Table model_table() {
  Table t;
  for (const auto& f : biped_fields()) t.push_back({f.name, Kind::Number, f.range});
  return t;
}
Table reference_table() {
  Table t;
  for (const auto& f : reference_fields()) t.push_back({f.name, Kind::Number, f.range});
  // One's own flexion instead of eq. (4): the Bézier ordinates c_1..c_m, or a CSV of samples
  // (t, angle) relative to the spec's folder.
  t.push_back({"bezier", Kind::Numbers, ValueDomain::between(-std::numbers::pi, std::numbers::pi)});
  t.push_back({"table", Kind::Text});
  return t;
}

const std::map<std::string, Table>& tables() {
  static const std::map<std::string, Table> t{
      // alt: what the figure shows, in words, for readers who cannot see it (the report's alt text).
      // target: the make target that builds a study beyond the paper (paper/extra/; default extras).
      {"",
       {{"id", Kind::Text},
        {"title", Kind::Text},
        {"alt", Kind::Text},
        {"caption", Kind::Text},
        {"assumed", Kind::Text},
        {"target", Kind::Text, {}, {"extras", "basin3d"}}}},
      {"model", model_table()},
      {"reference", reference_table()},
      {"plot",
       {{"size_mm", Kind::Numbers, up_to(2000)},
        {"dpi", Kind::Number, up_to(2400)},
        {"margin", Kind::Number, ValueDomain::between(0.0, 0.5)},
        // Absent or "best": placed where it covers no data (outside the axes when nothing is free).
        {"legend", Kind::Text, {}, {"best", "outside", "upper-left", "upper-right", "lower-left", "lower-right"}},
        // Schematic labels pinned to a compass place, "label@place" (place: e, ne, n, nw, w, sw, s,
        // se, c); the others move clear of the drawn lines.
        {"label_places", Kind::Texts},
        {"y", Kind::Texts, {}, {"T", "V", "mu", "clearance", "min_clearance"}},
        {"samples", Kind::Count, ValueDomain::count(2, 1e6)},
        {"t_end", Kind::Number, up_to(1e3)},
        {"stick_shift", Kind::Number, kAny},
        {"stick_rows", Kind::Count, ValueDomain::count(1, 100)},
        // One line style per curve of a figure's curves (Fig. 9's references).
        {"line_styles", Kind::Texts, {}, kLineStyles}}},
      {"simulation",
       {{"theta0", Kind::Number, ValueDomain::between(-std::numbers::pi, std::numbers::pi)},
        {"t_end", Kind::Number, up_to(1e4)},
        {"dt", Kind::Number, up_to(10)},
        {"rate", Kind::Number, up_to(1e5)},
        {"stick_interval", Kind::Number, up_to(1e3)},
        {"tolerance", Kind::Number, up_to(1e-2)},
        {"init", Kind::Numbers, kAny},
        {"start", Kind::Numbers, kAny},
        {"window", Kind::Numbers, ValueDomain::between(0.0, 1e4)},
        {"far_start", Kind::Numbers, kAny},
        {"far_steps", Kind::Count, ValueDomain::count(1, 1e6)},
        {"steps", Kind::Count, ValueDomain::count(1, 1e5)}}},
      {"sweep",
       {{"param", Kind::Text, {}, {"Am", "delta", "a2"}},
        {"from", Kind::Number, kAny},
        {"to", Kind::Number, kAny},
        {"step", Kind::Number, kPositive},
        {"radii", Kind::Numbers, up_to(1e3)},
        {"scuffing", Kind::Text, {}, {"ends-step", "ignored"}},
        {"max_steps", Kind::Count, ValueDomain::count(1, 1e6)}}},
      {"basin",
       {{"res", Kind::Count, ValueDomain::count(2, kMaxBasinRes)},
        {"max_steps", Kind::Count, ValueDomain::count(1, 1e6)},
        {"capture_tol", Kind::Number, up_to(1.0)},
        {"cycle_tol", Kind::Number, ValueDomain::between(0.0, 1.0)},
        {"max_period", Kind::Count, ValueDomain::count(1, 1000)}}},
      {"ball", {{"directions", Kind::Count, ValueDomain::count(1, 1e6)}}},
      // Beyond the paper: orbit diagrams and delayed feedback control.
      {"bifurcation",
       {{"param", Kind::Text, {}, {"Am", "delta"}},
        {"from", Kind::Number, kAny},
        {"to", Kind::Number, kAny},
        {"step", Kind::Number, kPositive},
        {"radii", Kind::Numbers, up_to(1e3)},
        {"scuffing", Kind::Text, {}, {"ends-step", "ignored"}},
        {"transient", Kind::Count, ValueDomain::count(0, 1e6)},
        {"record", Kind::Count, ValueDomain::count(1, 1e6)},
        {"max_period", Kind::Count, ValueDomain::count(1, 1024)}}},
      // Walking speed against the foot radius: the grid of R.
      {"speed_radius",
       {{"from", Kind::Number, up_to(1.0)}, {"to", Kind::Number, up_to(1.0)}, {"step", Kind::Number, kPositive}}},
      {"dfc",
       {{"gain", Kind::Number, kAny},
        {"state", Kind::Text, {}, {"th1", "dth1", "dth2"}},
        {"max_change", Kind::Number, kPositive},
        {"Am_from", Kind::Number, ValueDomain::between(0.0, std::numbers::pi)},
        {"Am_to", Kind::Number, ValueDomain::between(0.0, std::numbers::pi)},
        {"Am_step", Kind::Number, kPositive},
        {"K_from", Kind::Number, kAny},
        {"K_to", Kind::Number, kAny},
        {"K_samples", Kind::Count, ValueDomain::count(2, 1e5)},
        {"steps", Kind::Count, ValueDomain::count(1, 1e5)},
        {"kick", Kind::Number, ValueDomain::between(0.0, 1.0)},
        {"Am_beyond", Kind::Number, ValueDomain::between(0.0, std::numbers::pi)}}},
      // Rough ground: the GSN families and the variance check; MFPT versus σ.
      {"gsn",
       {{"radii", Kind::Numbers, up_to(1.0)},
        {"Am", Kind::Numbers, ValueDomain::between(0.0, 3.0)},
        {"delta", Kind::Numbers, ValueDomain::between(0.0, 1e3)},
        {"check_sigma", Kind::Number, ValueDomain::between(0.0, 0.05)},
        {"check_walks", Kind::Count, ValueDomain::count(2, 1e6)},
        {"check_steps", Kind::Count, ValueDomain::count(10, 1e7)},
        {"check_seed", Kind::Count, ValueDomain::count(0, 1e9)}}},
      {"mfpt",
       {{"radii", Kind::Numbers, up_to(1.0)},
        {"sigmas", Kind::Numbers, up_to(0.2)},
        {"walks", Kind::Count, ValueDomain::count(1, 1e9)},
        {"cap", Kind::Count, ValueDomain::count(1, 1e9)},
        {"seed", Kind::Count, ValueDomain::count(0, 1e9)},
        {"markov_res", Kind::Count, ValueDomain::count(2, 41)},
        {"markov_span", Kind::Number, up_to(10.0)},
        {"markov_dims", Kind::Count, ValueDomain::count(1, 4)},
        {"markov_nodes", Kind::Count, ValueDomain::count(1, 1e4)},
        {"convergence_R", Kind::Number, up_to(1.0)},
        {"convergence_sigma", Kind::Number, up_to(0.2)},
        {"convergence_res", Kind::Numbers, ValueDomain::count(3, 41)},
        {"tradeoff_sigmas", Kind::Numbers, up_to(0.2)},
        {"optimum_starts", Kind::Count, ValueDomain::count(1, 64)}}},
      {"schematic",
       {{"flexion", Kind::Number, kAny},
        {"theta2", Kind::Number, kAny},
        {"time", Kind::Number, kAny},
        {"posture", Kind::Numbers, kAny}}},
      {"pendulum",
       {{"flexion", Kind::Number, kAny},
        {"theta0", Kind::Number, ValueDomain::between(-std::numbers::pi, std::numbers::pi)}}},
      // Claims' inputs: the text's ranges for trends, the readings of Section 6.1, the
      // sensitivity to an assumed T_set, moved switching instants, the distance to Fig. 9's optimum.
      {"trends", {{"from", Kind::Number, kAny}, {"to", Kind::Number, kAny}}},
      {"readings",
       {{"stance", Kind::Texts, {}, {"derived", "table1"}}, {"scuffing", Kind::Texts, {}, {"ends-step", "ignored"}}}},
      {"sensitivity", {{"Tset", Kind::Numbers, up_to(1e3)}}},
      {"switching", {{"offsets", Kind::Numbers, ValueDomain::between(-1.0, 1.0)}}},
      {"distance",
       {{"Tset", Kind::Number, up_to(1e3)},
        {"delta_step", Kind::Number, up_to(1.0)},
        {"delta_to", Kind::Number, ValueDomain::between(0.0, 1e3)},
        {"cells", Kind::Count, ValueDomain::count(1, 1e7)}}},
      {"section51", {{"Tset", Kind::Number, up_to(1e3)}, {"steps", Kind::Count, ValueDomain::count(1, 1e5)}}},
      // The gait optimisation (kneewalk optimize): starts, limits, the Bézier size, the front's least speeds.
      {"optimize",
       {{"starts", Kind::Count, ValueDomain::count(1, 64)},
        {"seed", Kind::Count, ValueDomain::count(0, 1e9)},
        {"max_torque", Kind::Number, kPositive},
        {"max_multiplier", Kind::Number, ValueDomain::between(0.0, 1.0)},
        {"min_clearance", Kind::Number, kPositive},
        {"settle_margin", Kind::Number, ValueDomain::non_negative()},
        {"shape_size", Kind::Count, ValueDomain::count(1, 12)},
        {"pareto", Kind::Numbers, kPositive}}},
      {"history", {{"steps", Kind::Count, ValueDomain::count(1, 1000)}, {"rate", Kind::Number, up_to(1e5)}}},
      {"curves", {{"Tset", Kind::Numbers, kPositive}, {"delta", Kind::Numbers, ValueDomain::non_negative()}}},
  };
  return t;
}

// The tables each figure reads, besides the root keys and [plot]; "parameters" names the
// telescopic biped's file (Figs. 3-4).
const std::map<std::string, std::vector<std::string>>& figure_tables() {
  static const std::map<std::string, std::vector<std::string>> f{
      {"fig01", {"schematic", "model"}},
      {"fig02", {"pendulum", "simulation", "switching", "model"}},
      {"fig03", {"schematic", "parameters"}},
      {"fig04", {"simulation", "parameters"}},
      {"fig05", {"schematic", "model"}},
      {"fig06", {"reference", "simulation", "sensitivity", "model"}},
      {"fig07", {"reference", "simulation", "model"}},
      {"fig08", {"reference", "simulation", "model"}},
      {"fig09", {"reference", "curves", "distance", "model"}},
      {"fig10", {"reference", "simulation", "section51", "model"}},
      {"fig11", {"reference", "simulation", "model"}},
      {"fig12", {"reference", "sweep", "readings", "trends", "model"}},
      {"fig13", {"reference", "sweep", "trends", "model"}},
      {"fig14", {"reference", "sweep", "trends", "model"}},
      {"fig15", {"reference", "basin", "ball", "model"}},
      {"fig16", {"reference", "model"}},
      {"basin3d", {"reference", "basin", "model"}},
      {"optimize", {"reference", "optimize", "history", "model"}},
      {"orbit_am", {"reference", "bifurcation", "model"}},
      {"orbit_delta", {"reference", "bifurcation", "model"}},
      {"dfc_region", {"reference", "dfc", "model"}},
      {"dfc_compare", {"reference", "dfc", "model"}},
      {"speed_radius", {"reference", "speed_radius", "model"}},
      {"dfc_basin", {"reference", "basin", "dfc", "model"}},
      {"gsn", {"reference", "gsn", "model"}},
      {"mfpt", {"reference", "mfpt", "model"}},
  };
  return f;
}

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Number: return "a number";
    case Kind::Count: return "a whole number";
    case Kind::Text: return "a string";
    case Kind::Numbers: return "an array of numbers";
    case Kind::Texts: return "an array of strings";
  }
  return "?";
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

Spec Spec::load(const std::string& path, Profile profile) {
  Spec s;
  s.path_ = path;
  try {
    s.table_ = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw std::runtime_error(path + ":" + std::to_string(where.line) + ": " + std::string(e.description()));
  }
  toml::table ci;
  if (const toml::node* c = s.table_.get("ci")) {
    if (!c->is_table()) s.fail("ci", "must be a table of tables");
    ci = *c->as_table();
    s.table_.erase("ci");
  }
  s.id_ = s.text("id");
  if (s.id_.empty()) s.fail("id", "missing");
  if (!ci.empty()) {
    Spec reduced = s;
    reduced.path_ = path + " [ci]";  // errors in an override name where it came from
    reduced.apply_overrides(ci);
    reduced.profile_ = Profile::Ci;
    reduced.check_schema();
    reduced.path_ = path;
    if (profile == Profile::Ci) return reduced;
  }
  s.check_schema();
  return s;
}

Spec Spec::with_dpi(double dpi) const {
  if (!(dpi > 0.0 && dpi <= 2400.0))
    throw std::invalid_argument("dpi = " + format_number(dpi) + ": must be in (0, 2400]");
  Spec s = *this;
  if (!s.table_.contains("plot")) s.table_.insert("plot", toml::table{});
  s.table_.get("plot")->as_table()->insert_or_assign("dpi", dpi);
  return s;
}

void Spec::apply_overrides(const toml::table& ci) {
  for (const auto& [name, node] : ci) {
    const std::string top(name.str());
    if (!node.is_table()) fail("ci." + top, "must be a table (it overrides the keys of [" + top + "])");
    if (!table_.contains(top)) table_.insert(top, toml::table{});
    toml::table* target = table_.get(top)->as_table();
    if (!target) fail("ci." + top, "overrides [" + top + "], which is not a table");
    for (const auto& [key, value] : *node.as_table()) target->insert_or_assign(key, value);
  }
}

void Spec::check_schema() const {
  const auto figure = figure_tables().find(id_);
  if (figure == figure_tables().end()) fail("id", "unknown figure '" + id_ + "'");
  std::vector<std::string> allowed{"", "plot"};
  allowed.insert(allowed.end(), figure->second.begin(), figure->second.end());
  const bool may_name_parameters = std::count(allowed.begin(), allowed.end(), "parameters") > 0;

  auto check_value = [&](const std::string& key, const Key& k, const toml::node& n) {
    auto fail_type = [&] { fail(key, "must be " + std::string(kind_name(k.kind))); };
    auto check_number = [&](const toml::node& v, const std::string& what) {
      if (!v.is_number()) fail_type();
      const double x = *v.value<double>();
      if (!k.range.contains(x)) fail(key, what + format_number(x) + " must be " + k.range.describe());
    };
    auto check_text = [&](const toml::node& v) {
      if (!v.is_string()) fail_type();
      const std::string t = *v.value<std::string>();
      if (!k.choices.empty() && std::find(k.choices.begin(), k.choices.end(), t) == k.choices.end())
        fail(key, "'" + t + "' is not one of: " + join(k.choices));
    };
    switch (k.kind) {
      case Kind::Number: check_number(n, ""); break;
      case Kind::Count:
        // An integer too large for int would wrap (4294967298 became 2): range-check the int64.
        if (!n.is_integer()) fail_type();
        check_number(n, "");
        break;
      case Kind::Text: check_text(n); break;
      case Kind::Numbers:
      case Kind::Texts: {
        const toml::array* a = n.as_array();
        if (!a) fail_type();
        // An empty list leaves its study nothing to do: a dataset of headers only, and success.
        if (a->empty() && k.kind == Kind::Numbers) fail(key, "must be a non-empty array of numbers");
        for (const auto& v : *a) k.kind == Kind::Numbers ? check_number(v, "element ") : check_text(v);
      }
    }
  };

  for (const auto& [name, node] : table_) {
    const std::string top(name.str());
    if (node.is_table()) {
      if (std::find(allowed.begin() + 1, allowed.end(), top) == allowed.end() || !tables().count(top))
        fail(top, "unknown table [" + top + "] for " + id_);
      const Table& schema = tables().at(top);
      for (const auto& [sub, value] : *node.as_table()) {
        const std::string key = top + "." + std::string(sub.str());
        const auto k = std::find_if(schema.begin(), schema.end(), [&](const Key& c) { return c.name == sub.str(); });
        if (k == schema.end()) fail(key, "unknown key");
        check_value(key, *k, value);
      }
      continue;
    }
    if (top == "parameters" && may_name_parameters) {
      check_value(top, {top, Kind::Text}, node);
      continue;
    }
    const Table& root = tables().at("");
    const auto k = std::find_if(root.begin(), root.end(), [&](const Key& c) { return c.name == top; });
    if (k == root.end()) fail(top, "unknown key");
    check_value(top, *k, node);
  }
  // Work the values imply, refused before it starts.
  const double t_end = number("simulation.t_end", 0.0);
  for (const char* per : {"simulation.dt", "simulation.rate"}) {
    if (!has(per) || t_end == 0.0) continue;
    const double n = std::string(per) == "simulation.dt" ? t_end / number(per) : t_end * number(per);
    if (n > kMaxSamples)
      fail(per, "simulation.t_end and " + std::string(per) + " ask for " + format_number(n) +
                    " samples, over the limit of " + format_number(kMaxSamples));
  }
}

toml::node_view<const toml::node> Spec::at(const std::string& key) const { return table_.at_path(key); }

void Spec::fail(const std::string& key, const std::string& what) const {
  throw std::runtime_error(path_ + ": key '" + key + "': " + what);
}

bool Spec::has(const std::string& key) const { return static_cast<bool>(at(key)); }

double Spec::number(const std::string& key) const {
  const auto v = at(key).value<double>();
  if (!v) fail(key, has(key) ? "not a number" : "missing");
  return *v;
}

double Spec::number(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }

int Spec::integer(const std::string& key, int fallback) const {
  if (!has(key)) return fallback;
  const auto v = at(key).value<int64_t>();
  if (!v || !at(key).is_integer()) fail(key, "not an integer");
  if (*v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max()) fail(key, "out of range");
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
  for (const auto& f : biped_fields()) p.*f.member = number(std::string("model.") + f.name, p.*f.member);
  validated(p);
  return p;
}

ReferenceParams Spec::reference() const {
  ReferenceParams r;
  for (const auto& f : reference_fields()) r.*f.member = number(std::string("reference.") + f.name, r.*f.member);
  if (has("reference.bezier") && has("reference.table"))
    fail("reference.table", "give either a Bezier flexion (bezier) or a sampled one (table), not both");
  if (has("reference.bezier")) {
    r.shape = numbers("reference.bezier");
    if (!has("reference.delta")) r.delta = 0.0;
  }
  if (has("reference.table")) {
    const std::filesystem::path file = std::filesystem::path(path_).parent_path() / text("reference.table");
    r = with_knee_table(r, read_knee_table(file.string()), has("reference.Tset"), has("reference.delta"));
  }
  validated(r);
  return r;
}

template <class P>
void Spec::validated(const P& p) const {
  try {
    p.validate();
  } catch (const ParameterError& e) {
    throw std::runtime_error(path_ + ": " + e.what());  // a bad file, not a bad command line
  }
}

}  // namespace kneewalk::figures
