// Basin of attraction (Section 6.3). See basin.hpp for the membership and early-stop rules.
#include "analysis/basin.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "analysis/parallel.hpp"
#include "model/fields.hpp"
#include "io/progress.hpp"

namespace kneewalk::analysis {

namespace {
constexpr std::array<std::string_view, kBasinClassCount> kClassNames = {
    "basin", "fell", "stepped-back", "settling-time-violated", "scuffed", "no-heel-strike", "other-gait",
    "not-converged"};
}  // namespace

std::string_view to_string(BasinClass c) { return kClassNames[static_cast<int>(c)]; }

std::optional<BasinClass> basin_class_from_string(std::string_view s) {
  for (int k = 0; k < kBasinClassCount; ++k)
    if (kClassNames[k] == s) return static_cast<BasinClass>(k);
  return std::nullopt;
}

BasinClass basin_class_of(sim::Outcome failure) {
  switch (failure) {
    case sim::Outcome::Fell: return BasinClass::Fell;
    case sim::Outcome::SteppedBack: return BasinClass::SteppedBack;
    case sim::Outcome::SettlingTimeViolated: return BasinClass::SettlingTimeViolated;
    case sim::Outcome::Scuffed: return BasinClass::Scuffed;
    case sim::Outcome::NoHeelStrike:
    case sim::Outcome::IntegrationStalled:  // no heel strike within the bounded work
      return BasinClass::NoHeelStrike;
    case sim::Outcome::Walked: break;
  }
  throw std::logic_error("basin_class_of: a walked step is no failure");
}

// ---------------------------------------------------------------------------------------------
RelativeMetric::RelativeMetric(const Vec3& x_star) : center(x_star) {
  for (int k = 0; k < 3; ++k) scale[k] = std::abs(x_star[k]) > 1e-12 ? std::abs(x_star[k]) : 1.0;
}

double RelativeMetric::distance(const Vec3& a, const Vec3& b) const {
  return ((a - b).cwiseQuotient(scale)).norm();
}

Vec3 RelativeMetric::along(const Vec3& u, double r) const { return center + r * u.cwiseProduct(scale); }

// ---------------------------------------------------------------------------------------------
BasinClassifier::BasinClassifier(sim::Walker w, const Vec3& fixed_point, const BasinOptions& opt)
    : walker_(std::move(w)), metric_(fixed_point), opt_(opt) {
  if (opt_.max_steps < 1) throw std::invalid_argument("basin: max_steps must be at least 1");
  if (opt_.max_period < 1) throw std::invalid_argument("basin: max_period must be at least 1");
}

namespace {
constexpr double kMinimalPeriodRatio = 1000.0;  // ≥ 1 / |1 + μ| for any multiplier μ > −0.999
}  // namespace

BasinPoint BasinClassifier::classify(const Vec3& x0) const {
  const int K = opt_.max_period;
  std::vector<Vec3> history(static_cast<std::size_t>(K) + 1);  // ring buffer of the last K + 1 iterates
  std::vector<int> confirm(static_cast<std::size_t>(K) + 1, 0);  // consecutive cycle hits per period
  Vec3 x = x0;
  for (int n = 0;; ++n) {
    const double d = metric_.from_center(x);
    if (d <= opt_.capture_tol) return {BasinClass::Basin, n, 1};
    history[static_cast<std::size_t>(n % (K + 1))] = x;
    if (opt_.cycle_tol > 0.0) {
      std::vector<double> r(static_cast<std::size_t>(K) + 1, 0.0);  // r[k] = |x_n − x_{n−k}|_rel
      for (int k = 1; k <= K && k <= n; ++k) {
        r[static_cast<std::size_t>(k)] = metric_.distance(x, history[static_cast<std::size_t>((n - k) % (K + 1))]);
        auto& c = confirm[static_cast<std::size_t>(k)];
        c = r[static_cast<std::size_t>(k)] <= opt_.cycle_tol ? c + 1 : 0;
        if (c < opt_.cycle_confirm) continue;
        // Period k is minimal only if every proper divisor d leaves a residual far above r_k. A
        // period-1 orbit approached along a negative multiplier μ also repeats after 2 steps,
        // with r_1 / r_2 = 1 / |1 + μ| (≈ 9 here) that stays bounded; a true period-2 orbit
        // keeps r_1 at its size while r_2 → 0.
        bool minimal = true;
        for (int d = 1; d < k; ++d)
          if (k % d == 0 && r[static_cast<std::size_t>(d)] < kMinimalPeriodRatio * r[static_cast<std::size_t>(k)]) minimal = false;
        if (minimal) return {BasinClass::OtherGait, n, k};
      }
    }
    if (n == opt_.max_steps) return {BasinClass::NotConverged, n, 0};
    const MapStep m = poincare_map(walker_, x);
    if (!m.next) return {basin_class_of(m.step.outcome), n + 1, 0};
    x = *m.next;
  }
}

// ---------------------------------------------------------------------------------------------
BasinSetup::BasinSetup() {
  sim.scuffing = sim::Scuffing::Ignored;
  sim.measure_work = false;
}

BasinModel make_basin_model(const BasinSetup& s) {
  const sim::Walker w(s.params, s.ref, s.sim);
  GaitFixedPoint g = find_gait(w, paper_fixed_point());
  if (!g.fp.converged) g = settle_and_find_gait(w, paper_fixed_point(), 200);
  if (!g.fp.converged || !g.fp.stable())
    throw std::runtime_error("basin: no stable period-1 gait near the printed fixed point for these parameters");
  return {g, BasinClassifier(w, g.fp.x, s.basin)};
}

// ---------------------------------------------------------------------------------------------
std::size_t BasinGrid::size() const {
  std::size_t n = 1;
  for (const auto& a : axes) n *= static_cast<std::size_t>(a.n);
  return n;
}

std::array<int, 3> BasinGrid::indices(std::size_t i) const {
  std::array<int, 3> idx{0, 0, 0};
  for (std::size_t k = 0; k < axes.size(); ++k) {
    idx[k] = static_cast<int>(i % static_cast<std::size_t>(axes[k].n));
    i /= static_cast<std::size_t>(axes[k].n);
  }
  return idx;
}

Vec3 BasinGrid::point(std::size_t i) const {
  Vec3 x = base;
  const auto idx = indices(i);
  for (std::size_t k = 0; k < axes.size(); ++k) x[axes[k].coord] = axes[k].value(idx[k]);
  return x;
}

nlohmann::json BasinGrid::to_json() const {
  nlohmann::json a = nlohmann::json::array();
  static const char* names[3] = {"theta1", "dtheta1", "dtheta2"};
  for (const auto& ax : axes) a.push_back({{"coord", names[ax.coord]}, {"lo", ax.lo}, {"hi", ax.hi}, {"n", ax.n}});
  return {{"name", name}, {"base", {base[0], base[1], base[2]}}, {"axes", a}};
}

namespace {
// Refused before any work: a grid whose rows alone would not fit in memory.
void check_res(int res, int dims) {
  checked_count("basin resolution", res, Range::count(2, kMaxBasinRes));
  const double points = std::pow(double(res), dims);
  if (points > kMaxBasinPoints)
    throw ParameterError("invalid parameter basin resolution = " + std::to_string(res) + ": a grid of " +
                         format_number(points) + " points is over the limit of " + format_number(kMaxBasinPoints));
}
constexpr double kAngleMax = 0.4;  // support-leg angle magnitude range [rad]
constexpr double kRateMax = 3.0;   // angular velocity range [rad/s]
}  // namespace

BasinGrid paper_slice(char name, const Vec3& fp, int res) {
  check_res(res, 2);
  BasinGrid g;
  g.name = std::string(1, name);
  g.base = fp;
  const GridAxis th1{0, 0.0, -kAngleMax, res}, dth1{1, 0.0, kRateMax, res}, dth2{2, 0.0, kRateMax, res};
  switch (name) {
    case 'a': g.axes = {dth1, dth2}; break;
    case 'b': g.axes = {th1, dth1}; break;
    case 'c': g.axes = {th1, dth2}; break;
    default: throw std::invalid_argument(std::string("slice '") + name + "': expected a, b or c");
  }
  return g;
}

BasinGrid basin_volume(const Vec3& fp, int res) {
  check_res(res, 3);
  BasinGrid g;
  g.name = "volume";
  g.base = fp;
  g.axes = {{0, 0.0, -kAngleMax, res}, {1, 0.0, kRateMax, res}, {2, 0.0, kRateMax, res}};
  return g;
}

// ---------------------------------------------------------------------------------------------
Shard parse_shard(const std::string& text) {
  const auto fail = [&](const std::string& why) -> Shard {
    throw std::invalid_argument("--shard " + text + ": " + why);
  };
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

std::vector<std::size_t> shard_indices(std::size_t n, const Shard& shard) {
  std::vector<std::size_t> idx;
  idx.reserve(n / static_cast<std::size_t>(shard.count) + 1);
  for (std::size_t i = static_cast<std::size_t>(shard.index); i < n; i += static_cast<std::size_t>(shard.count))
    idx.push_back(i);
  return idx;
}

std::vector<BasinPoint> classify_points(const BasinClassifier& c, const BasinGrid& g,
                                        const std::vector<std::size_t>& indices, unsigned threads,
                                        io::Progress* progress) {
  std::vector<BasinPoint> out(indices.size());
  parallel_for(indices.size(), threads, [&](std::size_t k) {
    out[k] = c.classify(g.point(indices[k]));
    if (progress) progress->advance();
  });
  return out;
}

// ---------------------------------------------------------------------------------------------
std::vector<std::string> basin_columns() {
  return {"grid", "i", "ix", "iy", "iz", "theta1", "dtheta1", "dtheta2", "class", "steps", "period"};
}

void append_rows(io::Dataset& d, const BasinGrid& g, const std::vector<std::size_t>& indices,
                 const std::vector<BasinPoint>& points) {
  if (indices.size() != points.size()) throw std::invalid_argument("append_rows: one result per index");
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const std::size_t i = indices[k];
    const auto idx = g.indices(i);
    const Vec3 x = g.point(i);
    const BasinPoint& p = points[k];
    d.add_row({g.name, std::to_string(i), std::to_string(idx[0]), std::to_string(idx[1]), std::to_string(idx[2]),
               io::number(x[0]), io::number(x[1]), io::number(x[2]), std::string(to_string(p.cls)),
               std::to_string(p.steps), std::to_string(p.period)});
  }
}

nlohmann::json basin_meta(const BasinSetup& s, const BasinModel& m, const std::vector<BasinGrid>& grids) {
  nlohmann::json g = nlohmann::json::array();
  for (const auto& grid : grids) g.push_back(grid.to_json());
  const Vec3& x = m.gait.fp.x;
  const sim::JointState j = sim::from_section(x);
  std::vector<double> mods;
  for (auto mu : m.gait.fp.multipliers) mods.push_back(std::abs(mu));
  const BasinOptions& o = s.basin;
  return {{"grids", g},
          {"model", io::to_json(s.params)},
          {"reference", io::to_json(s.ref)},
          {"scuffing", sim::to_string(s.sim.scuffing)},
          {"integrator", {{"abs", s.sim.tol.abs}, {"rel", s.sim.tol.rel}}},
          {"fixed_point", {{"section", {x[0], x[1], x[2]}},
                           {"state", {j.th[0], j.th[1], j.th[2], j.dth[0], j.dth[1], j.dth[2]}},
                           {"multipliers", mods}}},
          {"metric", "relative: sqrt(sum(((x_i - x*_i)/|x*_i|)^2)) over (theta1, dtheta1, dtheta2)"},
          {"rules", {{"max_steps", o.max_steps},
                     {"capture_tol", o.capture_tol},
                     {"cycle_tol", o.cycle_tol},
                     {"cycle_confirm", o.cycle_confirm},
                     {"max_period", o.max_period}}}};
}

BasinSummary summarize(const io::Dataset& d, const std::string& grid) {
  BasinSummary s;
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
  auto where = [&](std::size_t r, const std::string& col) { return path + ": row " + std::to_string(r + 1) + ", " + col; };
  for (const char* col : {"i", "ix", "iy", "iz", "steps", "period"}) {
    const auto v = d.numbers(col);
    for (std::size_t r = 0; r < v.size(); ++r)
      if (!Range::count(0, 9e15).contains(v[r]))
        throw std::runtime_error(where(r, col) + " = " + format_number(v[r]) + ": must be a whole number >= 0");
  }
  for (const char* col : {"theta1", "dtheta1", "dtheta2"}) {
    const auto v = d.numbers(col);
    for (std::size_t r = 0; r < v.size(); ++r)
      if (!std::isfinite(v[r])) throw std::runtime_error(where(r, col) + " = " + format_number(v[r]) + ": must be finite");
  }
  const auto classes = d.strings("class");
  for (std::size_t r = 0; r < classes.size(); ++r)
    if (!basin_class_from_string(classes[r]))
      throw std::runtime_error(where(r, "class") + ": unknown class '" + classes[r] + "'");
}
}  // namespace

MergedBasin merge_basin_parts(const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::runtime_error("basin-merge: no parts given");
  MergedBasin out;
  nlohmann::json run;  // the meta every part must share
  int count = 0;
  std::vector<std::string> seen;
  std::vector<std::pair<std::size_t, std::vector<std::string>>> rows;
  std::size_t expected = 0;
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
      for (const auto& g : meta.at("grids")) {
        std::size_t size = 1;
        for (const auto& a : g.at("axes")) size *= a.at("n").get<std::size_t>();
        expected += size;
      }
    } else if (meta != run || n != count) {
      throw std::runtime_error(path + ": from a different run than " + paths.front() + " (parameters or shard count differ)");
    }
    if (index < 0 || index >= count) throw std::runtime_error(path + ": shard index out of range");
    if (!seen[static_cast<std::size_t>(index)].empty())
      throw std::runtime_error(path + ": shard " + std::to_string(index) + " given twice (also " +
                               seen[static_cast<std::size_t>(index)] + ")");
    seen[static_cast<std::size_t>(index)] = path;
    const io::Dataset d = io::read_csv(path);
    if (d.columns() != basin_columns()) throw std::runtime_error(path + ": not a basin dataset (columns differ)");
    if (out.data.columns().empty()) out.data = io::Dataset(d.columns());
    check_basin_rows(path, d);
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

// ---------------------------------------------------------------------------------------------
std::vector<Vec3> fibonacci_sphere(int n) {
  std::vector<Vec3> u;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    u.emplace_back(r * std::cos(golden * k), r * std::sin(golden * k), z);
  }
  return u;
}

BallResult basin_ball(const BasinClassifier& c, const BallOptions& opt, unsigned threads, io::Progress* progress) {
  if (opt.directions < 1) throw std::invalid_argument("basin-ball: at least one direction");
  if (!(opt.march > 0.0) || !(opt.tolerance > 0.0) || !(opt.max_radius > opt.march))
    throw std::invalid_argument("basin-ball: march, tolerance and max_radius must be positive, max_radius > march");
  BallResult res;
  const auto dirs = fibonacci_sphere(opt.directions);
  res.directions.resize(dirs.size());
  parallel_for(dirs.size(), threads, [&](std::size_t k) {
    const Vec3& u = dirs[k];
    BallDirection& b = res.directions[k];
    b.direction = u;
    b.exit = opt.max_radius;
    double in = 0.0, out = -1.0;
    BasinClass out_class = BasinClass::Basin;
    const int marches = static_cast<int>(std::ceil(opt.max_radius / opt.march));
    for (int s = 1; s <= marches; ++s) {
      const double r = std::min(opt.max_radius, s * opt.march);
      const BasinPoint p = c.classify(c.metric().along(u, r));
      if (p.cls != BasinClass::Basin) {
        out = r;
        out_class = p.cls;
        break;
      }
      in = r;
    }
    if (out > 0.0) {
      while (out - in > opt.tolerance) {
        const double mid = 0.5 * (in + out);
        const BasinPoint p = c.classify(c.metric().along(u, mid));
        if (p.cls == BasinClass::Basin) {
          in = mid;
        } else {
          out = mid;
          out_class = p.cls;
        }
      }
      b.exit = 0.5 * (in + out);
      b.exit_class = out_class;
    }
    if (progress) progress->advance();
  });
  res.radius = opt.max_radius;
  for (const auto& b : res.directions)
    if (b.exit < res.radius) {
      res.radius = b.exit;
      res.worst_direction = b.direction;
      res.worst_class = b.exit_class;
    }
  return res;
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

}  // namespace kneewalk::analysis
