#include "study/bifurcation.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "analysis/parallel.hpp"
#include "model/fields.hpp"
#include "study/params_json.hpp"

namespace kneewalk::study::bifurcation {

using namespace analysis;

namespace {

sim::SimOptions sim_options(const Config& c) {
  sim::SimOptions so;
  so.scuffing = c.scuffing;
  return so;
}

// The orbit of a recorded value counts as periodic when its points repeat to this (∞-norm).
constexpr double kPeriodTolerance = 1e-6;
constexpr int kMaxPeriod = 16;

}  // namespace

Result run(const Config& c, const Progress& progress) {
  Result res;
  res.config = c;
  res.grid = sweep_grid(c.from, c.to, c.step);
  const std::size_t nr = c.radii.size();
  res.radii.resize(nr);
  const double nominal = param_value(c.param, c.base, c.ref);
  std::size_t s = 0;
  for (std::size_t i = 1; i < res.grid.size(); ++i)
    if (std::abs(res.grid[i] - nominal) < std::abs(res.grid[s] - nominal)) s = i;
  auto model = [&](std::size_t k, BipedParams& b, ReferenceParams& r) {
    b = c.base;
    b.R = c.radii[k];
    r = c.ref;
    b.validate();
    r.validate();
  };
  // A settled start at the nominal value, per radius.
  std::vector<std::optional<Vec3>> seeds(nr);
  const unsigned threads = thread_count(c.threads);
  ContinuationOptions co;
  co.scuffing = c.scuffing;
  co.fixed_points = false;
  parallel_for(nr, threads, [&](std::size_t k) {
    BipedParams b;
    ReferenceParams r;
    model(k, b, r);
    set_param(c.param, res.grid[s], b, r);
    seeds[k] = initial_state(b, r, co);
  });
  const analysis::ProgressFn advance = progress.phase("bifurcation " + std::string(to_string(c.param)), 2 * nr);
  const auto tick = [&advance] {
    if (advance) advance();
  };
  // Tasks: the orbit diagram and the cascade of each radius, the costlier diagrams first.
  parallel_for(2 * nr, threads, [&](std::size_t t) {
    const std::size_t k = t % nr;
    RadiusResult& out = res.radii[k];
    out.R = c.radii[k];
    BipedParams b;
    ReferenceParams r;
    model(k, b, r);
    if (!seeds[k]) {
      tick();
      return;
    }
    if (t < nr) {
      out.orbit = bif::orbit_diagram(b, r, c.param, res.grid, *seeds[k], sim_options(c), c.orbit);
    } else if (c.cascade) {
      out.cascade = bif::follow_cascade(b, r, c.param, res.grid, s, *seeds[k], sim_options(c), c.branches);
    }
    tick();
  });
  for (std::size_t k = 0; k < nr; ++k)
    if (res.radii[k].orbit.empty()) res.radii[k].orbit.resize(res.grid.size());
  return res;
}

io::Dataset to_orbit_dataset(const Result& r) {
  const std::string pname(to_string(r.config.param));
  io::Dataset d({"R", pname, "n", "th1", "dth1", "dth2", "outcome", "lyapunov"});
  for (const RadiusResult& rr : r.radii)
    for (std::size_t i = 0; i < r.grid.size(); ++i) {
      const bif::OrbitValue& v = rr.orbit[i];
      const std::string outcome = v.computed ? std::string(sim::to_string(v.outcome)) : "not-computed";
      if (v.points.empty()) {
        d.add_row({io::number(rr.R), io::number(r.grid[i]), "0", "nan", "nan", "nan", outcome, "nan"});
        continue;
      }
      for (std::size_t n = 0; n < v.points.size(); ++n) {
        const Vec3& x = v.points[n];
        d.add_row({io::number(rr.R), io::number(r.grid[i]), std::to_string(n), io::number(x[0]), io::number(x[1]),
                   io::number(x[2]), outcome, io::number(v.lyapunov)});
      }
    }
  return d;
}

io::Dataset to_branch_dataset(const Result& r) {
  const std::string pname(to_string(r.config.param));
  io::Dataset d({"R", pname, "period", "point", "th1", "dth1", "dth2", "stable", "mult_neg_real", "rho"});
  for (const RadiusResult& rr : r.radii)
    for (const bif::Branch& br : rr.cascade.branches)
      for (const bif::BranchValue& v : br.values) {
        double neg = INFINITY;
        for (auto z : v.orbit.multipliers)
          if (std::abs(z.imag()) < 1e-9) neg = std::min(neg, z.real());
        const double rho = v.orbit.multipliers.empty() ? NAN : std::abs(v.orbit.multipliers[0]);
        for (std::size_t p = 0; p < v.orbit.points.size(); ++p) {
          const Vec3& x = v.orbit.points[p];
          d.add_row({io::number(rr.R), io::number(v.value), std::to_string(br.period), std::to_string(p),
                     io::number(x[0]), io::number(x[1]), io::number(x[2]), v.orbit.stable() ? "1" : "0",
                     std::isfinite(neg) ? io::number(neg) : "nan", io::number(rho)});
        }
      }
  return d;
}

nlohmann::json sidecar(const Result& r) {
  const Config& c = r.config;
  nlohmann::json radii = nlohmann::json::array(), rows = nlohmann::json::array();
  const double nominal = param_value(c.param, c.base, c.ref);
  for (const RadiusResult& rr : r.radii) {
    nlohmann::json j{{"R", rr.R}};
    // The walk's range: the run of walked values around the nominal one, and what ends it.
    std::size_t s = 0;
    for (std::size_t i = 1; i < r.grid.size(); ++i)
      if (std::abs(r.grid[i] - nominal) < std::abs(r.grid[s] - nominal)) s = i;
    auto walked = [&](std::size_t i) { return rr.orbit[i].computed && rr.orbit[i].outcome == sim::Outcome::Walked; };
    if (walked(s)) {
      std::size_t lo = s, hi = s;
      while (lo > 0 && walked(lo - 1)) --lo;
      while (hi + 1 < r.grid.size() && walked(hi + 1)) ++hi;
      auto end = [&](std::size_t last, bool inside, std::size_t bad) {
        return nlohmann::json{{"last_walked", r.grid[last]},
                              {"first_failing", inside ? nlohmann::json(r.grid[bad]) : nlohmann::json(nullptr)},
                              {"why", inside ? std::string(sim::to_string(rr.orbit[bad].outcome)) : "grid end"}};
      };
      j["lower"] = end(lo, lo > 0, lo > 0 ? lo - 1 : 0);
      j["upper"] = end(hi, hi + 1 < r.grid.size(), hi + 1 < r.grid.size() ? hi + 1 : hi);
      // The nominal value's orbit: its period and its distance from the paper's fixed point.
      const auto& pts = rr.orbit[s].points;
      double dist = 0.0;
      for (const Vec3& x : pts) dist = std::max(dist, (x - paper_fixed_point()).cwiseAbs().maxCoeff());
      j["nominal"] = {{"value", r.grid[s]},
                      {"period", bif::orbit_period(pts, kPeriodTolerance, kMaxPeriod)},
                      {"distance_to_paper_fixed_point", dist}};
      // Periods along the range (0: not periodic within the record) and the Lyapunov exponent.
      nlohmann::json periods = nlohmann::json::array();
      double lmax = -INFINITY, at = 0.0;
      int chaotic = 0;
      for (std::size_t i = lo; i <= hi; ++i) {
        periods.push_back(bif::orbit_period(rr.orbit[i].points, kPeriodTolerance, kMaxPeriod));
        if (rr.orbit[i].lyapunov > lmax) lmax = rr.orbit[i].lyapunov, at = r.grid[i];
        if (rr.orbit[i].lyapunov > 0.0) ++chaotic;
      }
      j["periods"] = periods;
      j["lyapunov_max"] = lmax;
      j["lyapunov_max_at"] = at;
      j["lyapunov_positive_values"] = chaotic;
    }
    nlohmann::json flips = nlohmann::json::array(), branches = nlohmann::json::array();
    for (const auto& f : rr.cascade.flips) flips.push_back({{"value", f.value}, {"period", f.period}});
    for (const auto& b : rr.cascade.branches) {
      nlohmann::json bj{{"period", b.period}, {"end", b.end}, {"end_value", b.end_value}};
      if (!b.values.empty()) bj["from"] = b.values.front().value, bj["to"] = b.values.back().value;
      if (!b.below.empty()) bj["below"] = b.below, bj["below_value"] = b.below_value;
      branches.push_back(bj);
    }
    j["flips"] = flips;
    j["flip_ratios"] = rr.cascade.ratios;
    j["branches"] = branches;
    // The report's table row: the flips and what ends the deepest branch and the walk.
    auto text = [](const nlohmann::json& v) {
      return v.is_null() ? std::string("none") : format_number(v.get<double>());
    };
    const auto& last = rr.cascade.branches.empty() ? bif::Branch{} : rr.cascade.branches.back();
    nlohmann::json row{
        {"R", rr.R},
        {"flips", flips.empty() ? nlohmann::json("none") : nlohmann::json(nullptr)},
        {"deepest_period", last.period},
        {"deepest_end", last.end + " at " + format_number(last.end_value)},
        {"ratio", rr.cascade.ratios.empty() ? nlohmann::json("no cascade") : nlohmann::json(rr.cascade.ratios.back())}};
    if (!flips.empty()) {
      std::string f;
      for (const auto& x : rr.cascade.flips)
        f += (f.empty() ? "" : ", ") + format_number(x.value) + " (P" + std::to_string(x.period) + ")";
      row["flips"] = f;
    }
    if (j.contains("upper")) {
      row["walk"] = text(j["lower"]["last_walked"]) + " – " + text(j["upper"]["last_walked"]);
      row["walk_ends"] = j["lower"]["why"].get<std::string>() + " / " + j["upper"]["why"].get<std::string>();
      row["lyapunov_max"] = j["lyapunov_max"];
    }
    rows.push_back(row);
    radii.push_back(j);
  }
  return {{"study", std::string(to_string(c.param))},
          {"from", c.from},
          {"to", c.to},
          {"step", c.step},
          {"radii", c.radii},
          {"model", to_json(c.base)},
          {"reference", to_json(c.ref)},
          {"scuffing", sim::to_string(c.scuffing)},
          {"transient", c.orbit.transient},
          {"record", c.orbit.record},
          {"period_tolerance", kPeriodTolerance},
          {"per_radius", radii},
          {"rows", rows}};
}

}  // namespace kneewalk::study::bifurcation
