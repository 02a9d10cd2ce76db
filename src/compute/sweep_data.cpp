#include "compute/sweep_data.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "analysis/sweep.hpp"
#include "geometry/interval.hpp"
#include "study/sweep.hpp"
#include "io/dataset.hpp"

namespace kneewalk::figures {

namespace {

// Sections 6.1–6.2 describe each study by trends over the convergent values: T and V̄ grow
// with A_m and δ, μ falls then rises, the clearance falls as a2 grows; a larger foot walks
// faster with lower μ and clears less. Each trend is measured pair by pair along the grid, over
// the paper's own range only (spec: trends.from, trends.to; our grids go past it), on the orbit
// means of convergent walking (a period-2 gait by the mean of its two steps). The step period
// and speed are also read on the period-1 fixed point (stable or not), the other plain reading
// once the gait has bifurcated.
using Value = analysis::SweepValue;
double mean_clearance(const Value& v) {
  double c = 0.0;
  for (const auto& b : v.branches) c += b.gait.clearance / v.branches.size();
  return c;
}
double period(const Value& v) { return v.mean_period; }
double speed(const Value& v) { return v.mean_speed; }
double mu(const Value& v) { return v.mean_specific_resistance; }
double period1_T(const Value& v) { return v.fp_gait.step_period; }
double period1_V(const Value& v) { return v.fp_gait.speed; }
bool walks(const Value& v) { return v.convergent(); }
bool walks_period1(const Value& v) { return v.convergent() && v.fp_converged; }

// The stretch of the grid a trend is read over; grid values come from repeated steps and may
// miss its ends by rounding.
constexpr double kGridSlack = 1e-9;

// Does y grow (sign +1) or fall (−1) strictly between successive counted values of one radius?
// "until": the last value before the first pair that breaks it (null when none does).
nlohmann::json monotone(const std::vector<double>& grid, const std::vector<Value>& vals, const Interval& in,
                        double (*y)(const Value&), int sign, bool (*counted)(const Value&) = walks) {
  const Value* prev = nullptr;
  double prev_x = 0.0;
  int pairs = 0, broken = 0;
  nlohmann::json until = nullptr;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!in.contains(grid[i], kGridSlack) || !counted(vals[i])) continue;
    if (prev) {
      ++pairs;
      if (!(sign * (y(vals[i]) - y(*prev)) > 0.0)) {
        if (until.is_null()) until = prev_x;
        ++broken;
      }
    }
    prev = &vals[i];
    prev_x = grid[i];
  }
  return {{"holds", pairs > 0 && broken == 0}, {"pairs", pairs}, {"broken_pairs", broken}, {"holds_until", until}};
}

// μ first falls, then rises: strictly down to its least value, strictly up after it, and the
// least value is not at an end of the convergent range.
nlohmann::json valley(const std::vector<double>& grid, const std::vector<Value>& vals, const Interval& in) {
  std::vector<double> x, m;
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (in.contains(grid[i], kGridSlack) && vals[i].convergent()) x.push_back(grid[i]), m.push_back(mu(vals[i]));
  if (m.size() < 3) return {{"holds", false}};
  std::size_t lo = 0;
  for (std::size_t i = 1; i < m.size(); ++i)
    if (m[i] < m[lo]) lo = i;
  int broken = 0;
  for (std::size_t i = 1; i < m.size(); ++i)
    if (i <= lo ? !(m[i] < m[i - 1]) : !(m[i] > m[i - 1])) ++broken;
  return {{"holds", broken == 0 && lo > 0 && lo + 1 < m.size()}, {"broken_pairs", broken}, {"least_at", x[lo]}};
}

// At every value where both radii converge, does the larger foot have the larger y (sign +1)
// or the smaller (−1)?
nlohmann::json larger_foot(const study::sweep::Result& r, const Interval& in, double (*y)(const Value&), int sign) {
  int compared = 0, broken = 0;
  for (std::size_t k = 0; k + 1 < r.values.size(); ++k)
    for (std::size_t i = 0; i < r.grid.size(); ++i) {
      const Value &a = r.values[k][i], &b = r.values[k + 1][i];
      if (!in.contains(r.grid[i], kGridSlack) || !a.convergent() || !b.convergent()) continue;
      ++compared;
      if (!(sign * (y(b) - y(a)) > 0.0)) ++broken;
    }
  return {{"holds", compared > 0 && broken == 0}, {"compared", compared}, {"broken", broken}};
}

// A grid value as the report's tables print it (6 significant digits, not the CSV's 17).
std::string short_number(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

std::string until_text(const nlohmann::json& m) {
  return m["holds"].get<bool>()
             ? "holds"
             : "holds up to " +
                   (m["holds_until"].is_null() ? std::string("–") : short_number(m["holds_until"].get<double>()));
}

nlohmann::json trends(const Spec& spec, const study::sweep::Result& r) {
  const Interval in{spec.number("trends.from", r.grid.front()), spec.number("trends.to", r.grid.back())};
  nlohmann::json per_radius = nlohmann::json::array(), table = nlohmann::json::array();
  const bool a2 = r.config.param == analysis::SweepParam::A2;
  for (std::size_t k = 0; k < r.values.size(); ++k) {
    const auto& v = r.values[k];
    nlohmann::json t{{"R", r.config.radii[k]}};
    if (a2) {
      t["clearance_falls"] = monotone(r.grid, v, in, mean_clearance, -1);
    } else {
      t["T_grows"] = monotone(r.grid, v, in, period, +1);
      t["V_grows"] = monotone(r.grid, v, in, speed, +1);
      t["T_and_V_grow"] = t["T_grows"]["holds"].get<bool>() && t["V_grows"]["holds"].get<bool>();
      t["period1_T_grows"] = monotone(r.grid, v, in, period1_T, +1, walks_period1);
      t["period1_V_grows"] = monotone(r.grid, v, in, period1_V, +1, walks_period1);
      t["mu_falls_then_rises"] = valley(r.grid, v, in);
      table.push_back({{"R", r.config.radii[k]},
                       {"orbit_T", until_text(t["T_grows"])},
                       {"orbit_V", until_text(t["V_grows"])},
                       {"period1_T", until_text(t["period1_T_grows"])},
                       {"period1_V", until_text(t["period1_V_grows"])}});
    }
    per_radius.push_back(t);
  }
  nlohmann::json foot;
  if (a2) {
    foot["lower_clearance"] = larger_foot(r, in, mean_clearance, -1);
  } else {
    foot["faster"] = larger_foot(r, in, speed, +1);
    foot["lower_mu"] = larger_foot(r, in, mu, -1);
  }
  return {{"from", in.lo}, {"to", in.hi}, {"per_radius", per_radius}, {"larger_foot", foot}, {"readings", table}};
}

study::sweep::Config sweep_config(const Spec& spec, const DataOptions& opt) {
  study::sweep::Config s;
  const std::string name = spec.text("sweep.param");
  const auto param = analysis::parse_sweep_param(name);
  if (!param) throw std::runtime_error(spec.path() + ": sweep.param must be Am, delta or a2, not '" + name + "'");
  s.param = *param;
  s.from = spec.number("sweep.from");
  s.to = spec.number("sweep.to");
  s.step = spec.number("sweep.step", s.step);
  if (spec.has("sweep.radii")) s.radii = spec.numbers("sweep.radii");
  s.base = spec.biped();
  s.ref = spec.reference();
  s.continuation.scuffing = *sim::scuffing_from_string(spec.text("sweep.scuffing", "ends-step"));
  s.continuation.max_steps = spec.integer("sweep.max_steps", s.continuation.max_steps);
  s.threads = opt.threads;
  return s;
}

// Section 6.1 keeps Table I "except a2, a3, r2, r3" without saying whether the stance leg
// follows the segments, and Fig. 12's scuffing rule is not printed: the study's range ends and
// period doublings under each of the four readings (spec: [readings] stance, scuffing).
// The spec's own reading is `main`, already computed.
nlohmann::json readings(const Spec& spec, const study::sweep::Config& base, const study::sweep::Result& main,
                        const study::Progress& progress) {
  nlohmann::json rows = nlohmann::json::array();
  const BipedParams table1;
  for (const std::string& stance : spec.texts("readings.stance"))
    for (const std::string& scuffing : spec.texts("readings.scuffing")) {
      if (stance != "derived" && stance != "table1")
        throw std::runtime_error(spec.path() + ": readings.stance must be \"derived\" or \"table1\"");
      study::sweep::Config s = base;
      if (stance == "table1") s.base.stance_kept = BipedParams::StanceLeg{table1.m1(), table1.r1(), table1.I()};
      s.continuation.scuffing = *sim::scuffing_from_string(scuffing);
      const bool same = s.base.stance_kept.has_value() == base.base.stance_kept.has_value() &&
                        s.continuation.scuffing == base.continuation.scuffing;
      const nlohmann::json sum = study::sweep::sidecar(same ? main : study::sweep::run(s, progress)).at("summary");
      for (const auto& x : sum) {
        auto end = [&](const char* side) {
          if (!x.value("any_convergent", false)) return std::string("no gait");
          const auto& e = x[side];
          return e["range_end"].is_null()
                     ? "grid end (" + short_number(e["last_convergent"].get<double>()) + ")"
                     : short_number(e["range_end"].get<double>()) + " (then " + e["why"].get<std::string>() + ")";
        };
        const bool any = x.value("any_convergent", false);
        rows.push_back({{"stance", stance == "derived" ? "derived from the segments" : "kept at Table I"},
                        {"scuffing", scuffing},
                        {"R", x["R"]},
                        {"lower", end("lower")},
                        {"upper", end("upper")},
                        {"period_doubling",
                         any && !x["period_doublings"].empty() ? x["period_doublings"][0] : nlohmann::json(nullptr)}});
      }
    }
  return rows;
}

}  // namespace

void sweep_figure_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  const study::sweep::Config s = sweep_config(spec, opt);
  const std::string name(analysis::to_string(s.param));
  const study::sweep::Result r = study::sweep::run(s, opt.progress);
  nlohmann::json meta = study::sweep::sidecar(r);
  meta["figure"] = spec.id();
  meta["trends"] = trends(spec, r);
  const io::Dataset table = study::sweep::to_dataset(r);
  // Where convergent walking starts to scuff, per radius (the paper: δ above about 0.33 s).
  const auto R = table.numbers("R"), value = table.numbers(name), scuffed = table.numbers("scuffed");
  const auto outcome = table.strings("outcome");
  nlohmann::json first_scuff = nlohmann::json::array();
  for (double radius : s.radii) {
    nlohmann::json v = nullptr;
    for (std::size_t i = 0; i < table.rows(); ++i)
      if (R[i] == radius && outcome[i] == "walked" && scuffed[i] != 0.0 && (v.is_null() || value[i] < v.get<double>()))
        v = value[i];
    first_scuff.push_back(v);
  }
  meta["first_scuffing"] = first_scuff;
  if (spec.has("readings")) meta["readings"] = readings(spec, s, r, opt.progress);
  io::write_dataset(dataset_path(dir, spec.id()), table, meta);
}

}  // namespace kneewalk::figures
