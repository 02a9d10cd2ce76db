#include "study/sweep.hpp"

#include <cmath>
#include <complex>
#include <sstream>
#include <nlohmann/json.hpp>

#include "study/params_json.hpp"

namespace kneewalk::study::sweep {

using namespace analysis;

namespace {

nlohmann::json summary_json(const Result& r) {
  nlohmann::json out = nlohmann::json::array();
  auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); };
  for (const RadiusSummary& s : r.summary) {
    nlohmann::json j{{"R", s.R}, {"any_convergent", s.any}};
    if (s.any) {
      // range_end: the last convergent value when walking ended inside the grid; null when it
      // ran to the grid's end (then the grid, not the gait, ended the range).
      auto end = [](const RangeEnd& e) {
        const nlohmann::json found = e.found ? nlohmann::json(e.last) : nlohmann::json(nullptr);
        return nlohmann::json{{"last_convergent", e.last},
                              {"range_end", found},
                              {"first_failing", e.found ? nlohmann::json(e.first_bad) : nlohmann::json(nullptr)},
                              {"why", e.why}};
      };
      j["lower"] = end(s.lower);
      j["upper"] = end(s.upper);
      j["optimum"] = s.optimum;
      j["optimum_specific_resistance"] = s.optimum_mu;
      j["period_doublings"] = s.period_doublings;
      j["first_period2"] = opt(s.first_period2);
    }
    out.push_back(j);
  }
  return out;
}

double mean_clearance(const SweepValue& v) {
  double c = 0.0;
  for (const auto& b : v.branches) c += b.gait.clearance / v.branches.size();
  return c;
}
double period(const SweepValue& v) { return v.mean_period; }
double speed(const SweepValue& v) { return v.mean_speed; }
double mu(const SweepValue& v) { return v.mean_specific_resistance; }
double period1_T(const SweepValue& v) { return v.fp_gait.step_period; }
double period1_V(const SweepValue& v) { return v.fp_gait.speed; }
bool walks(const SweepValue& v) { return v.convergent(); }
bool walks_period1(const SweepValue& v) { return v.convergent() && v.fp_converged; }

// Grid values come from repeated steps and may miss the range's ends by rounding.
constexpr double kGridSlack = 1e-9;

// Sign +1: grows, −1: falls, between successive counted values of one radius.
Monotone monotone(const std::vector<double>& grid, const std::vector<SweepValue>& vals, const Interval& in,
                  double (*y)(const SweepValue&), int sign, bool (*counted)(const SweepValue&) = walks) {
  const SweepValue* prev = nullptr;
  double prev_x = 0.0;
  Monotone m;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!in.contains(grid[i], kGridSlack) || !counted(vals[i])) continue;
    if (prev) {
      ++m.pairs;
      if (!(sign * (y(vals[i]) - y(*prev)) > 0.0)) {
        if (!m.holds_until) m.holds_until = prev_x;
        ++m.broken_pairs;
      }
    }
    prev = &vals[i];
    prev_x = grid[i];
  }
  m.holds = m.pairs > 0 && m.broken_pairs == 0;
  return m;
}

Valley valley(const std::vector<double>& grid, const std::vector<SweepValue>& vals, const Interval& in) {
  std::vector<double> x, m;
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (in.contains(grid[i], kGridSlack) && vals[i].convergent()) x.push_back(grid[i]), m.push_back(mu(vals[i]));
  if (m.size() < 3) return {};
  std::size_t lo = 0;
  for (std::size_t i = 1; i < m.size(); ++i)
    if (m[i] < m[lo]) lo = i;
  int broken = 0;
  for (std::size_t i = 1; i < m.size(); ++i)
    if (i <= lo ? !(m[i] < m[i - 1]) : !(m[i] > m[i - 1])) ++broken;
  return {.read = true, .holds = broken == 0 && lo > 0 && lo + 1 < m.size(), .broken_pairs = broken, .least_at = x[lo]};
}

// Sign +1: the larger foot has the larger value, −1: the smaller.
FootComparison larger_foot(const Result& r, const Interval& in, double (*y)(const SweepValue&), int sign) {
  FootComparison f;
  for (std::size_t k = 0; k + 1 < r.values.size(); ++k)
    for (std::size_t i = 0; i < r.grid.size(); ++i) {
      const SweepValue &a = r.values[k][i], &b = r.values[k + 1][i];
      if (!in.contains(r.grid[i], kGridSlack) || !a.convergent() || !b.convergent()) continue;
      ++f.compared;
      if (!(sign * (y(b) - y(a)) > 0.0)) ++f.broken;
    }
  f.holds = f.compared > 0 && f.broken == 0;
  return f;
}

nlohmann::json monotone_json(const Monotone& m) {
  return {{"holds", m.holds},
          {"pairs", m.pairs},
          {"broken_pairs", m.broken_pairs},
          {"holds_until", m.holds_until ? nlohmann::json(*m.holds_until) : nlohmann::json(nullptr)}};
}
nlohmann::json valley_json(const Valley& v) {
  if (!v.read) return {{"holds", false}};
  return {{"holds", v.holds}, {"broken_pairs", v.broken_pairs}, {"least_at", v.least_at}};
}
nlohmann::json foot_json(const FootComparison& f) {
  return {{"holds", f.holds}, {"compared", f.compared}, {"broken", f.broken}};
}

// A grid value as the report's tables print it (6 significant digits, not the CSV's 17).
std::string short_number(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

std::string until_text(const Monotone& m) {
  return m.holds ? "holds" : "holds up to " + (m.holds_until ? short_number(*m.holds_until) : std::string("–"));
}

}  // namespace

Result run(const Config& c, const Progress& progress) {
  const std::size_t work = c.radii.size() * sweep_grid(c.from, c.to, c.step).size();
  SweepResult s = run_sweep({.param = c.param,
                             .from = c.from,
                             .to = c.to,
                             .step = c.step,
                             .radii = c.radii,
                             .base = c.base,
                             .ref = c.ref,
                             .continuation = c.continuation,
                             .threads = c.threads},
                            progress.phase("sweep " + std::string(to_string(c.param)), work));
  return {c, std::move(s.grid), s.start_index, std::move(s.values), std::move(s.summary)};
}

nlohmann::json sidecar(const Result& r) {
  const Config& s = r.config;
  nlohmann::json j{{"study", std::string(to_string(s.param))},
                   {"from", s.from},
                   {"to", s.to},
                   {"step", s.step},
                   {"radii", s.radii},
                   {"model", to_json(s.base)},
                   {"reference", to_json(s.ref)},
                   {"scuffing", sim::to_string(s.continuation.scuffing)},
                   {"max_steps", s.continuation.max_steps},
                   {"settle_tolerance", s.continuation.settle_tolerance},
                   {"continuation_start", r.grid[r.start_index]},
                   {"summary", summary_json(r)}};
  // The multiplier columns are then the controlled map's three largest and its spectral radius.
  if (s.continuation.control) j["dfc"] = dfc::to_json(*s.continuation.control);
  return j;
}

Trends trends(const TrendsConfig& c, const Result& r) {
  Trends t;
  t.param = r.config.param;
  t.range = {c.from.value_or(r.grid.front()), c.to.value_or(r.grid.back())};
  const Interval& in = t.range;
  const bool a2 = t.param == SweepParam::A2;
  for (std::size_t k = 0; k < r.values.size(); ++k) {
    const std::vector<SweepValue>& v = r.values[k];
    RadiusTrends rt;
    rt.R = r.config.radii[k];
    if (a2) {
      rt.clearance_falls = monotone(r.grid, v, in, mean_clearance, -1);
    } else {
      rt.T_grows = monotone(r.grid, v, in, period, +1);
      rt.V_grows = monotone(r.grid, v, in, speed, +1);
      rt.period1_T_grows = monotone(r.grid, v, in, period1_T, +1, walks_period1);
      rt.period1_V_grows = monotone(r.grid, v, in, period1_V, +1, walks_period1);
      rt.mu_falls_then_rises = valley(r.grid, v, in);
    }
    // Where convergent walking starts to scuff (the paper: δ above about 0.33 s); the grid ascends.
    for (std::size_t i = 0; i < r.grid.size() && !rt.first_scuffing; ++i)
      if (v[i].convergent())
        for (const BranchPoint& b : v[i].branches)
          if (b.gait.scuffed) rt.first_scuffing = r.grid[i];
    t.per_radius.push_back(rt);
  }
  if (a2) {
    t.lower_clearance = larger_foot(r, in, mean_clearance, -1);
  } else {
    t.faster = larger_foot(r, in, speed, +1);
    t.lower_mu = larger_foot(r, in, mu, -1);
  }
  return t;
}

nlohmann::json sidecar(const Trends& t) {
  const bool a2 = t.param == SweepParam::A2;
  nlohmann::json per_radius = nlohmann::json::array(), table = nlohmann::json::array(),
                 first_scuffing = nlohmann::json::array();
  for (const RadiusTrends& rt : t.per_radius) {
    nlohmann::json j{{"R", rt.R}};
    if (a2) {
      j["clearance_falls"] = monotone_json(rt.clearance_falls);
    } else {
      j["T_grows"] = monotone_json(rt.T_grows);
      j["V_grows"] = monotone_json(rt.V_grows);
      j["T_and_V_grow"] = rt.T_grows.holds && rt.V_grows.holds;
      j["period1_T_grows"] = monotone_json(rt.period1_T_grows);
      j["period1_V_grows"] = monotone_json(rt.period1_V_grows);
      j["mu_falls_then_rises"] = valley_json(rt.mu_falls_then_rises);
      table.push_back({{"R", rt.R},
                       {"orbit_T", until_text(rt.T_grows)},
                       {"orbit_V", until_text(rt.V_grows)},
                       {"period1_T", until_text(rt.period1_T_grows)},
                       {"period1_V", until_text(rt.period1_V_grows)}});
    }
    per_radius.push_back(j);
    first_scuffing.push_back(rt.first_scuffing ? nlohmann::json(*rt.first_scuffing) : nlohmann::json(nullptr));
  }
  nlohmann::json foot;
  if (a2) {
    foot["lower_clearance"] = foot_json(t.lower_clearance);
  } else {
    foot["faster"] = foot_json(t.faster);
    foot["lower_mu"] = foot_json(t.lower_mu);
  }
  return {{"trends",
           {{"from", t.range.lo},
            {"to", t.range.hi},
            {"per_radius", per_radius},
            {"larger_foot", foot},
            {"readings", table}}},
          {"first_scuffing", first_scuffing}};
}

std::vector<RangeReading> readings(const ReadingsConfig& c, const Result& main, const Progress& progress) {
  std::vector<RangeReading> rows;
  const BipedParams table1;
  const Config& base = main.config;
  for (const Stance stance : c.stances)
    for (const sim::Scuffing scuffing : c.scuffings) {
      Config s = base;
      if (stance == Stance::KeptAtTable1)
        s.base.stance_kept = BipedParams::StanceLeg{table1.m1(), table1.r1(), table1.I()};
      s.continuation.scuffing = scuffing;
      const bool same = s.base.stance_kept.has_value() == base.base.stance_kept.has_value() &&
                        s.continuation.scuffing == base.continuation.scuffing;
      const std::vector<RadiusSummary> summary = same ? main.summary : run(s, progress).summary;
      for (const RadiusSummary& x : summary) rows.push_back({stance, scuffing, x});
    }
  return rows;
}

nlohmann::json sidecar(const std::vector<RangeReading>& all) {
  nlohmann::json rows = nlohmann::json::array();
  for (const RangeReading& r : all) {
    const RadiusSummary& x = r.summary;
    auto end = [&](const RangeEnd& e) {
      if (!x.any) return std::string("no gait");
      return e.found ? short_number(e.last) + " (then " + e.why + ")" : "grid end (" + short_number(e.last) + ")";
    };
    rows.push_back({{"stance", r.stance == Stance::Derived ? "derived from the segments" : "kept at Table I"},
                    {"scuffing", sim::to_string(r.scuffing)},
                    {"R", x.R},
                    {"lower", end(x.lower)},
                    {"upper", end(x.upper)},
                    {"period_doubling", x.any && !x.period_doublings.empty() ? nlohmann::json(x.period_doublings[0])
                                                                             : nlohmann::json(nullptr)}});
  }
  return rows;
}

io::Dataset to_dataset(const Result& r) {
  const std::string pname(to_string(r.config.param));
  io::Dataset d({"R",           pname,      "branch",    "period",        "T",
                 "V",           "mu",       "clearance", "min_clearance", "scuffed",
                 "orbit_T",     "orbit_V",  "orbit_mu",  "steps",         "outcome",
                 "fp_T",        "fp_V",     "fp_mu",     "fp_clearance",  "mult1_re",
                 "mult1_im",    "mult2_re", "mult2_im",  "mult3_re",      "mult3_im",
                 "mult_max_abs"});
  const std::string nan = "nan";
  for (std::size_t k = 0; k < r.values.size(); ++k) {
    for (std::size_t i = 0; i < r.grid.size(); ++i) {
      const SweepValue& v = r.values[k][i];
      std::vector<std::string> fp_cells;
      if (v.fp_converged) {
        fp_cells = {io::number(v.fp_gait.step_period), io::number(v.fp_gait.speed),
                    io::number(v.fp_gait.specific_resistance), io::number(v.fp_gait.clearance)};
        for (int j = 0; j < 3; ++j) {
          const auto z = j < static_cast<int>(v.multipliers.size()) ? v.multipliers[j] : std::complex<double>(NAN, NAN);
          fp_cells.push_back(io::number(z.real()));
          fp_cells.push_back(io::number(z.imag()));
        }
        fp_cells.push_back(io::number(v.multipliers.empty() ? NAN : std::abs(v.multipliers[0])));
      } else {
        fp_cells.assign(11, nan);
      }
      auto row_start = [&](int branch) {
        return std::vector<std::string>{io::number(r.config.radii[k]), io::number(r.grid[i]), std::to_string(branch),
                                        std::to_string(v.period())};
      };
      if (!v.branches.empty()) {
        for (int b = 0; b < v.period(); ++b) {
          const GaitDescriptors& g = v.branches[b].gait;
          std::vector<std::string> row = row_start(b);
          for (double x : {g.step_period, g.speed, g.specific_resistance, g.clearance, g.min_clearance})
            row.push_back(io::number(x));
          row.push_back(g.scuffed ? "1" : "0");
          for (double x : {v.mean_period, v.mean_speed, v.mean_specific_resistance}) row.push_back(io::number(x));
          row.push_back(std::to_string(v.steps));
          row.push_back(v.status());
          row.insert(row.end(), fp_cells.begin(), fp_cells.end());
          d.add_row(std::move(row));
        }
      } else {
        std::vector<std::string> row = row_start(0);
        for (int j = 0; j < 5; ++j) row.push_back(nan);
        row.push_back("0");
        for (int j = 0; j < 3; ++j) row.push_back(nan);
        row.push_back(std::to_string(v.steps));
        row.push_back(v.status());
        row.insert(row.end(), fp_cells.begin(), fp_cells.end());
        d.add_row(std::move(row));
      }
    }
  }
  return d;
}

}  // namespace kneewalk::study::sweep
