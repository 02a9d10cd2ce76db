#include "study/basin.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>
#include <nlohmann/json.hpp>

#include "analysis/parallel.hpp"
#include "study/basin_ball.hpp"
#include "study/field_error.hpp"
#include "study/params_json.hpp"

namespace kneewalk::study::basin {

using namespace analysis;

std::vector<BasinGrid> grids(const Config& c, const Vec3& fp) {
  if (c.volume) return {basin_volume(fp, c.res.value_or(kDefaultVolumeRes))};
  std::vector<BasinGrid> g;
  double points = 0.0;
  for (char name : c.slices) {
    g.push_back(paper_slice(name, fp, c.res.value_or(kDefaultSliceRes)));
    points += static_cast<double>(g.back().size());
  }
  // Each slice is within the limit on its own; their rows are held together.
  if (points > kMaxBasinPoints)
    throw FieldError({"basin: " + std::to_string(g.size()) + " slices at ", "res",
                      " " + std::to_string(c.res.value_or(kDefaultSliceRes)) + " hold " + format_number(points) +
                          " points, over the limit of " + format_number(kMaxBasinPoints) + "; lower ",
                      "res", ""});
  return g;
}

Result run(const Config& c, const Progress& progress) {
  (void)grids(c, paper_fixed_point());  // a bad grid fails before the fixed point
  Result r{c, make_basin_model(c.setup), {}, {}};
  r.grids = grids(c, r.model.gait.fp.x);
  std::vector<std::pair<std::size_t, std::size_t>> work;  // (grid, point)
  for (const BasinGrid& g : r.grids) {
    r.classified.push_back({shard_indices(g.size(), c.shard.value_or(Shard{})), {}});
    for (std::size_t i : r.classified.back().indices) work.emplace_back(r.classified.size() - 1, i);
  }
  const analysis::ProgressFn advance = progress.phase("basin", work.size());
  std::vector<BasinPoint> points(work.size());
  parallel_for(work.size(), thread_count(c.threads), [&](std::size_t k) {
    points[k] = r.model.classifier.classify(r.grids[work[k].first].point(work[k].second));
    if (advance) advance();
  });
  auto next = points.begin();
  for (GridPoints& g : r.classified) {
    g.points.assign(next, next + static_cast<std::ptrdiff_t>(g.indices.size()));
    next += static_cast<std::ptrdiff_t>(g.indices.size());
  }
  return r;
}

io::Dataset to_dataset(const Result& r) {
  io::Dataset d(columns());
  for (std::size_t g = 0; g < r.grids.size(); ++g) {
    const BasinGrid& grid = r.grids[g];
    const GridPoints& c = r.classified[g];
    for (std::size_t k = 0; k < c.indices.size(); ++k) {
      const std::size_t i = c.indices[k];
      const auto idx = grid.indices(i);
      const Vec3 x = grid.point(i);
      const BasinPoint& p = c.points[k];
      d.add_row({grid.name, std::to_string(i), std::to_string(idx[0]), std::to_string(idx[1]), std::to_string(idx[2]),
                 io::number(x[0]), io::number(x[1]), io::number(x[2]), std::string(to_string(p.cls)),
                 std::to_string(p.steps), std::to_string(p.period)});
    }
  }
  return d;
}

nlohmann::json sidecar(const Result& r) {
  nlohmann::json j = model_json(r.config.setup, r.model);
  nlohmann::json g = nlohmann::json::array();
  for (const auto& grid : r.grids) g.push_back(grid.to_json());
  j["grids"] = g;
  if (r.config.shard) j["shard"] = {{"index", r.config.shard->index}, {"count", r.config.shard->count}};
  return j;
}

Shard parse_shard(const std::string& text) {
  const auto fail = [&](const std::string& why) -> Shard { throw FieldError("shard", text + ": " + why); };
  const auto slash = text.find('/');
  if (slash == std::string::npos) return fail("expected I/N, e.g. 0/4");
  Shard s;
  const auto parse = [](std::string_view v, int& out) {
    const auto r = std::from_chars(v.data(), v.data() + v.size(), out);
    return r.ec == std::errc{} && r.ptr == v.data() + v.size() && !v.empty();
  };
  const std::string_view t(text);
  if (!parse(t.substr(0, slash), s.index) || !parse(t.substr(slash + 1), s.count))
    return fail("expected two integers I/N, e.g. 0/4");
  if (s.count < 1) return fail("the shard count N must be at least 1");
  if (s.index < 0 || s.index >= s.count)
    return fail("the shard index I must lie in 0.." + std::to_string(s.count - 1) + " (0-based)");
  return s;
}

std::vector<std::string> columns() {
  return {"grid", "i", "ix", "iy", "iz", "theta1", "dtheta1", "dtheta2", "class", "steps", "period"};
}

nlohmann::json model_json(const BasinSetup& s, const BasinModel& m) {
  const Vec3& x = m.gait.fp.x;
  const sim::JointState j = sim::from_section(x);
  // Multipliers as [re, im] pairs, their moduli beside them (the one form in every JSON).
  auto pairs = [](const auto& zs) {
    nlohmann::json p = nlohmann::json::array();
    for (auto z : zs) p.push_back({z.real(), z.imag()});
    return p;
  };
  std::vector<double> mods;
  for (auto mu : m.gait.fp.multipliers) mods.push_back(std::abs(mu));
  const BasinOptions& o = s.basin;
  nlohmann::json out{{"model", study::to_json(s.params)},
                     {"reference", study::to_json(s.ref)},
                     {"scuffing", sim::to_string(s.sim.scuffing)},
                     {"integrator", {{"abs", s.sim.tol.abs}, {"rel", s.sim.tol.rel}}},
                     {"fixed_point",
                      {{"section", {x[0], x[1], x[2]}},
                       {"state", {j.th[0], j.th[1], j.th[2], j.dth[0], j.dth[1], j.dth[2]}},
                       {"multipliers", pairs(m.gait.fp.multipliers)},
                       {"multiplier_moduli", mods}}},
                     {"metric", "relative: sqrt(sum(((x_i - x*_i)/|x*_i|)^2)) over (theta1, dtheta1, dtheta2)"},
                     {"rules",
                      {{"max_steps", o.max_steps},
                       {"capture_tol", o.capture_tol},
                       {"cycle_tol", o.cycle_tol},
                       {"cycle_confirm", o.cycle_confirm},
                       {"max_period", o.max_period}}}};
  if (s.control) {
    std::vector<double> controlled;
    for (auto mu : m.controlled_multipliers) controlled.push_back(std::abs(mu));
    out["dfc"] = dfc::to_json(*s.control);
    out["dfc"]["multipliers"] = pairs(m.controlled_multipliers);
    out["dfc"]["multiplier_moduli"] = controlled;
  }
  return out;
}

Summary summarize(const io::Dataset& d, const std::string& grid) {
  Summary s;
  const auto grids = d.strings("grid"), classes = d.strings("class");
  const auto steps = d.numbers("steps");
  double total = 0.0;
  for (std::size_t r = 0; r < d.rows(); ++r) {
    if (!grid.empty() && grids[r] != grid) continue;
    const auto c = basin_class_from_string(classes[r]);
    if (!c) throw std::runtime_error("basin data: unknown class '" + classes[r] + "'");
    ++s.points;
    ++s.counts[static_cast<int>(*c)];
    total += steps[r];
  }
  s.mean_steps = s.points ? total / s.points : 0.0;
  return s;
}

// ---------------------------------------------------------------------------------------------
namespace {
// A part's rows are checked like any input: indices and counts whole and non-negative,
// coordinates finite, classes known.
void check_basin_rows(const std::string& path, const io::Dataset& d) {
  auto where = [&](std::size_t r, const std::string& col) {
    return path + ": row " + std::to_string(r + 1) + ", " + col;
  };
  for (const char* col : {"i", "ix", "iy", "iz", "steps", "period"}) {
    const auto v = d.numbers(col);
    for (std::size_t r = 0; r < v.size(); ++r)
      if (!ValueDomain::count(0, 9e15).contains(v[r]))
        throw std::runtime_error(where(r, col) + " = " + format_number(v[r]) + ": must be a whole number >= 0");
  }
  for (const char* col : {"theta1", "dtheta1", "dtheta2"}) {
    const auto v = d.numbers(col);
    for (std::size_t r = 0; r < v.size(); ++r)
      if (!std::isfinite(v[r]))
        throw std::runtime_error(where(r, col) + " = " + format_number(v[r]) + ": must be finite");
  }
  const auto classes = d.strings("class");
  for (std::size_t r = 0; r < classes.size(); ++r)
    if (!basin_class_from_string(classes[r]))
      throw std::runtime_error(where(r, "class") + ": unknown class '" + classes[r] + "'");
}

analysis::BasinGrid grid_of(const nlohmann::json& j) {
  static const std::map<std::string, int> kCoord{{"theta1", 0}, {"dtheta1", 1}, {"dtheta2", 2}};
  BasinGrid g;
  g.name = j.at("name").get<std::string>();
  const auto& b = j.at("base");
  g.base = Vec3(b.at(0).get<double>(), b.at(1).get<double>(), b.at(2).get<double>());
  for (const auto& a : j.at("axes"))
    g.axes.push_back({kCoord.at(a.at("coord").get<std::string>()), a.at("lo").get<double>(), a.at("hi").get<double>(),
                      a.at("n").get<int>()});
  return g;
}

// Every row must be a point of a grid the sidecar declares, as `basin` wrote it: its index
// within that grid, and the indices and coordinates of that point. Columns in columns() order.
void check_grid_rows(const std::string& path, const io::Dataset& d, const std::map<std::string, BasinGrid>& grids) {
  static const char* const kIndex[3] = {"ix", "iy", "iz"};
  static const char* const kCoord[3] = {"theta1", "dtheta1", "dtheta2"};
  const auto names = d.strings("grid");
  const auto index = d.numbers("i");
  for (std::size_t r = 0; r < d.rows(); ++r) {
    const std::string where = path + ": row " + std::to_string(r + 1) + ", ";
    const auto it = grids.find(names[r]);
    if (it == grids.end()) throw std::runtime_error(where + "grid '" + names[r] + "': not a grid of the sidecar");
    const BasinGrid& g = it->second;
    const std::string of = "grid " + g.name;
    if (!(index[r] < static_cast<double>(g.size())))
      throw std::runtime_error(where + "i = " + format_number(index[r]) + ": " + of + " has " +
                               std::to_string(g.size()) + " points");
    const std::size_t i = static_cast<std::size_t>(index[r]);
    const auto idx = g.indices(i);
    const Vec3 x = g.point(i);
    for (int k = 0; k < 3; ++k) {
      if (d.cell(r, 2 + k) != std::to_string(idx[k]))
        throw std::runtime_error(where + kIndex[k] + " = " + d.cell(r, 2 + k) + ": point " + std::to_string(i) +
                                 " of " + of + " has " + kIndex[k] + " = " + std::to_string(idx[k]));
      if (d.cell(r, 5 + k) != io::number(x[k]))
        throw std::runtime_error(where + kCoord[k] + " = " + d.cell(r, 5 + k) + ": point " + std::to_string(i) +
                                 " of " + of + " has " + kCoord[k] + " = " + format_number(x[k]));
    }
  }
}
}  // namespace

Merged merge_parts(const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::runtime_error("basin-merge: no parts given");
  Merged out;
  nlohmann::json run;  // the meta every part must share
  int count = 0;
  std::vector<std::string> seen;
  std::vector<std::pair<std::size_t, std::vector<std::string>>> rows;
  std::size_t expected = 0;
  std::map<std::string, BasinGrid> grids;  // the first part's, which every part shares
  for (const auto& path : paths) {
    nlohmann::json meta = io::read_sidecar(path);
    if (!meta.contains("shard") || !meta["shard"].contains("index") || !meta["shard"].contains("count"))
      throw std::runtime_error(path + ": not a basin shard (its sidecar has no \"shard\")");
    const int index = meta["shard"]["index"].get<int>(), n = meta["shard"]["count"].get<int>();
    meta.erase("shard");
    meta.erase("provenance");
    meta.erase("data");
    if (run.is_null()) {
      run = meta;
      count = n;
      seen.assign(static_cast<std::size_t>(n), "");
      for (const auto& j : meta.at("grids")) {
        const BasinGrid g = grid_of(j);
        expected += g.size();
        grids.emplace(g.name, g);
      }
    } else if (meta != run || n != count) {
      throw std::runtime_error(path + ": from a different run than " + paths.front() +
                               " (parameters or shard count differ)");
    }
    if (index < 0 || index >= count) throw std::runtime_error(path + ": shard index out of range");
    if (!seen[static_cast<std::size_t>(index)].empty())
      throw std::runtime_error(path + ": shard " + std::to_string(index) + " given twice (also " +
                               seen[static_cast<std::size_t>(index)] + ")");
    seen[static_cast<std::size_t>(index)] = path;
    const io::Dataset d = io::read_csv(path);
    if (d.columns() != columns()) throw std::runtime_error(path + ": not a basin dataset (columns differ)");
    if (out.data.columns().empty()) out.data = io::Dataset(d.columns());
    check_basin_rows(path, d);
    check_grid_rows(path, d, grids);
    for (std::size_t r = 0; r < d.rows(); ++r) {
      std::vector<std::string> cells(d.columns().size());
      for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = d.cell(r, c);
      rows.emplace_back(r, std::move(cells));
    }
  }
  for (int k = 0; k < count; ++k)
    if (seen[static_cast<std::size_t>(k)].empty())
      throw std::runtime_error("basin-merge: shard " + std::to_string(k) + "/" + std::to_string(count) + " is missing");
  // Canonical order: grids in the order the meta lists them, then point index.
  std::map<std::string, std::size_t> grid_order;
  for (const auto& g : run.at("grids")) grid_order.emplace(g.at("name").get<std::string>(), grid_order.size());
  auto key = [&](const std::vector<std::string>& cells) {
    const auto it = grid_order.find(cells[0]);
    if (it == grid_order.end()) throw std::runtime_error("basin-merge: row of unknown grid '" + cells[0] + "'");
    return std::make_pair(it->second, std::stoull(cells[1]));
  };
  std::sort(rows.begin(), rows.end(), [&](const auto& a, const auto& b) { return key(a.second) < key(b.second); });
  for (std::size_t r = 1; r < rows.size(); ++r)
    if (key(rows[r].second) == key(rows[r - 1].second))
      throw std::runtime_error("basin-merge: point " + rows[r].second[0] + "/" + rows[r].second[1] + " appears twice");
  if (rows.size() != expected)
    throw std::runtime_error("basin-merge: " + std::to_string(rows.size()) + " points, the grids hold " +
                             std::to_string(expected));
  for (auto& r : rows) out.data.add_row(std::move(r.second));
  out.meta = run;
  return out;
}

double slice_ball_radius(const io::Dataset& d, const RelativeMetric& m, const std::string& grid) {
  const auto grids = d.strings("grid"), classes = d.strings("class");
  const auto t1 = d.numbers("theta1"), w1 = d.numbers("dtheta1"), w2 = d.numbers("dtheta2");
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < d.rows(); ++k) {
    if (grids[k] != grid || classes[k] == "basin") continue;
    r = std::min(r, m.from_center(Vec3(t1[k], w1[k], w2[k])));
  }
  return r;
}

double cell_diagonal(const analysis::BasinGrid& g, const analysis::RelativeMetric& m) {
  double d2 = 0.0;
  for (const auto& a : g.axes) {
    const double step = std::abs(a.hi - a.lo) / (a.n - 1) / m.scale[a.coord];
    d2 += step * step;
  }
  return std::sqrt(d2);
}

namespace {

// "5.38 % in relative error" is not defined in the print: the ball's radius under each plain
// reading, from the same first exits along the directions.
struct Norm {
  const char* name;
  double (*norm)(const Vec3& y, const Vec3& dx, const Vec3& x);  // y: relative, dx: absolute deviation
};
const Norm kBallNorms[] = {
    {"component-wise relative, Euclidean norm (ours): sqrt(Σ(Δx_i/x*_i)²)",
     [](const Vec3& y, const Vec3&, const Vec3&) { return y.norm(); }},
    {"component-wise relative, max-norm: max|Δx_i/x*_i|",
     [](const Vec3& y, const Vec3&, const Vec3&) { return y.cwiseAbs().maxCoeff(); }},
    {"component-wise relative, 1-norm: Σ|Δx_i/x*_i|",
     [](const Vec3& y, const Vec3&, const Vec3&) { return y.cwiseAbs().sum(); }},
    {"‖Δx‖/‖x*‖ on the 3-D section (θ1, θ̇1, θ̇2)",
     [](const Vec3&, const Vec3& dx, const Vec3& x) { return dx.norm() / x.norm(); }},
    {"‖Δq‖/‖q*‖ in the 6-D state (θ1, θ2, θ3, θ̇1, θ̇2, θ̇3)",
     [](const Vec3&, const Vec3& dx, const Vec3& x) {
       // The 6-D state just after a heel strike: θ2 = θ3 = −θ1, θ̇3 = θ̇2.
       auto n6 = [](const Vec3& v) { return std::sqrt(3 * v[0] * v[0] + v[1] * v[1] + 2 * v[2] * v[2]); };
       return n6(dx) / n6(x);
     }},
};
constexpr std::size_t kBallNormCount = std::size(kBallNorms);

// Norm I of the unit direction u: the ball search's gauge (BallOptions::gauges).
template <std::size_t I>
double gauge(const Vec3& u, const RelativeMetric& m) {
  return kBallNorms[I].norm(u, u.cwiseProduct(m.scale), m.center);
}
template <std::size_t... I>
std::vector<double (*)(const Vec3&, const RelativeMetric&)> gauges(std::index_sequence<I...>) {
  return {&gauge<I>...};
}

}  // namespace

Readings readings(const ReadingsConfig& c, const Result& r, const Progress& progress) {
  const RelativeMetric& metric = r.model.classifier.metric();
  const io::Dataset d = to_dataset(r);
  Readings out;
  for (const BasinGrid& g : r.grids)
    out.grids.push_back({g.name, summarize(d, g.name), slice_ball_radius(d, metric, g.name), cell_diagonal(g, metric)});
  // The paper's 5.38 % ball, by bisection along evenly spread directions.
  BallOptions bo;
  bo.directions = c.ball_directions;
  bo.minimum_only = true;  // only the minima under the norms below are kept
  bo.gauges = gauges(std::make_index_sequence<kBallNormCount>{});
  out.ball_directions = bo.directions;
  out.ball = basin_ball::run({r.config.setup, bo, std::nullopt, r.config.threads}, progress).ball;
  for (const Norm& n : kBallNorms) {
    double best = INFINITY;
    for (const auto& dir : out.ball.directions) {
      const Vec3 y = dir.exit * dir.direction;
      best = std::min(best, n.norm(y, y.cwiseProduct(metric.scale), metric.center));
    }
    out.by_norm.push_back({n.name, 100.0 * best});
  }
  return out;
}

nlohmann::json sidecar(const Readings& r) {
  nlohmann::json summary = nlohmann::json::object();
  for (const GridReading& g : r.grids) {
    nlohmann::json shares = nlohmann::json::object();
    for (int k = 0; k < kBasinClassCount; ++k)
      if (g.summary.counts[k])
        shares[std::string(to_string(static_cast<BasinClass>(k)))] = g.summary.share(static_cast<BasinClass>(k));
    summary[g.grid] = {{"points", g.summary.points},         {"shares", shares},
                       {"mean_steps", g.summary.mean_steps}, {"nearest_non_member", g.nearest_non_member},
                       {"cell_diagonal", g.cell_diagonal},   {"contains_fixed_point", g.contains_fixed_point()}};
  }
  nlohmann::json rows = nlohmann::json::array();
  std::vector<double> radii;
  for (const BallReading& b : r.by_norm) {
    rows.push_back({{"reading", b.reading}, {"radius_percent", b.radius_percent}});
    radii.push_back(b.radius_percent);
  }
  const Vec3& w = r.ball.worst_direction;
  return {{"summary", summary},
          {"ball",
           {{"radius_percent", 100.0 * r.ball.radius},
            {"directions", r.ball_directions},
            {"worst_direction", {w[0], w[1], w[2]}},
            {"worst_class", std::string(to_string(r.ball.worst_class))},
            {"readings", rows},
            {"radius_percent_by_reading", radii}}}};
}

}  // namespace kneewalk::study::basin
