// Basin of attraction (Section 6.3). See basin.hpp for the membership and early-stop rules.
#include "analysis/basin.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "analysis/parallel.hpp"
#include "model/fields.hpp"

namespace kneewalk::analysis {

namespace {
constexpr std::array<std::string_view, kBasinClassCount> kClassNames = {
    "basin",   "fell",           "stepped-back", "settling-time-violated",
    "scuffed", "no-heel-strike", "other-gait",   "not-converged"};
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

double RelativeMetric::distance(const Vec3& a, const Vec3& b) const { return ((a - b).cwiseQuotient(scale)).norm(); }

Vec3 RelativeMetric::along(const Vec3& u, double r) const { return center + r * u.cwiseProduct(scale); }

// ---------------------------------------------------------------------------------------------
namespace {
// Where a walk hands over to the tail's model: 2 % of x* in the tail's norm. The quartic
// remainder (measured ≈ 11 s⁴) sets the bound's width at the capture ball.
constexpr double kTailEntry = 2e-2;
constexpr double kMinimalPeriodRatio = 1000.0;  // ≥ 1 / |1 + μ| for any multiplier μ > −0.999
}  // namespace

BasinClassifier::BasinClassifier(sim::Walker w, const Vec3& fixed_point, const BasinOptions& opt,
                                 std::optional<dfc::Control> control)
    : walker_(std::move(w)), metric_(fixed_point), opt_(opt), control_(control) {
  if (opt_.max_steps < 1) throw std::invalid_argument("basin: max_steps must be at least 1");
  if (opt_.max_period < 1) throw std::invalid_argument("basin: max_period must be at least 1");
  if (opt_.predict_tail && !control_) tail_ = BasinTail::fit(walker_, metric_.center, metric_.scale, kTailEntry);
}

BasinPoint BasinClassifier::classify(const Vec3& x0) const {
  const int K = opt_.max_period;
  const auto slot = [K](int n) { return static_cast<std::size_t>(n % (K + 1)); };
  // The walk so far. Where the tail's prediction begins it is copied, so that a test the
  // prediction cannot decide resumes the walk from there.
  struct Walk {
    int n = 0;
    Vec3 x, x_prev;
    double bound = 0.0;          // |x − the walked iterate|_rel (0 while walking)
    double z_bound = 0.0;        // the same in the tail's own norm
    std::vector<Vec3> history;   // ring buffer of the last K + 1 iterates
    std::vector<double> bounds;  // and of their bounds
    std::vector<int> confirm;    // consecutive cycle hits per period
  } w{0,
      x0,
      x0,
      0.0,
      0.0,
      std::vector<Vec3>(static_cast<std::size_t>(K) + 1),
      std::vector<double>(static_cast<std::size_t>(K) + 1, 0.0),
      std::vector<int>(static_cast<std::size_t>(K) + 1, 0)};
  std::optional<Walk> handover;  // set while the tail is predicted
  bool may_predict = tail_.has_value();
  const auto walk_from_handover = [&] {
    w = *handover;
    handover.reset();
    may_predict = false;
  };
  std::vector<double> r(static_cast<std::size_t>(K) + 1, 0.0);  // r[k] = |x_n − x_{n−k}|_rel
  for (;; ++w.n) {
    // The tests on x_n. A predicted iterate decides one only with its bound's margin; else
    // `undecided`, and the walk resumes from the handover.
    const double d =
        control_ ? std::max(metric_.from_center(w.x), metric_.from_center(w.x_prev)) : metric_.from_center(w.x);
    if (d + w.bound <= opt_.capture_tol) return {BasinClass::Basin, w.n, 1};
    bool undecided = handover && !(d - w.bound > opt_.capture_tol);
    w.history[slot(w.n)] = w.x;
    w.bounds[slot(w.n)] = w.bound;
    if (opt_.cycle_tol > 0.0 && !undecided) {
      for (int k = 1; k <= K && k <= w.n; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        r[i] = metric_.distance(w.x, w.history[slot(w.n - k)]);
        int& c = w.confirm[i];
        if (handover) {  // a predicted iterate must miss every period by its margin
          if (!(r[i] - w.bound - w.bounds[slot(w.n - k)] > opt_.cycle_tol)) {
            undecided = true;
            break;
          }
          c = 0;
          continue;
        }
        c = r[i] <= opt_.cycle_tol ? c + 1 : 0;
        if (c < opt_.cycle_confirm) continue;
        // Period k is minimal only if every proper divisor d leaves a residual far above r_k. A
        // period-1 orbit approached along a negative multiplier μ also repeats after 2 steps,
        // with r_1 / r_2 = 1 / |1 + μ| (≈ 9 here) that stays bounded; a true period-2 orbit
        // keeps r_1 at its size while r_2 → 0.
        bool minimal = true;
        for (int dv = 1; dv < k; ++dv)
          if (k % dv == 0 && r[static_cast<std::size_t>(dv)] < kMinimalPeriodRatio * r[i]) minimal = false;
        if (minimal) return {BasinClass::OtherGait, w.n, k};
      }
    }
    if (undecided) {
      walk_from_handover();
    } else if (w.n == opt_.max_steps) {
      return {BasinClass::NotConverged, w.n, 0};
    }
    // The step to x_{n+1}: predicted once within the tail's reach, else walked.
    if (!handover && may_predict && tail_->contains(w.x)) handover = w;
    if (handover) {
      if (const auto next = tail_->next({w.x, w.z_bound})) {
        w.x_prev = w.x;
        w.x = next->x;
        w.z_bound = next->z_bound;
        w.bound = tail_->metric_bound(*next);
        continue;
      }
      walk_from_handover();  // the prediction would leave the region the model was measured in
    }
    const MapStep m =
        control_ ? dfc::controlled_step(walker_, *control_, w.x, w.x_prev).map : poincare_map(walker_, w.x);
    if (!m.next) return {basin_class_of(m.step.outcome), w.n + 1, 0};
    w.x_prev = w.x;
    w.x = *m.next;
  }
}

// ---------------------------------------------------------------------------------------------
BasinSetup::BasinSetup() {
  sim.scuffing = sim::Scuffing::Ignored;
  sim.measure_work = false;
}

BasinModel make_basin_model(const BasinSetup& s) {
  const sim::Walker w(s.params, s.ref, s.sim);
  const GaitFixedPoint g = locate_gait(w, paper_fixed_point(), 200);
  if (!s.control) {
    if (!g.fp.converged || !g.fp.stable())
      throw std::runtime_error("basin: no stable period-1 gait near the printed fixed point for these parameters");
    return {g, BasinClassifier(w, g.fp.x, s.basin), {}};
  }
  // The controlled gait has the uncontrolled fixed point; the control decides its stability.
  const auto lin = g.fp.converged ? dfc::linearise(w, g.fp.x) : std::nullopt;
  if (!lin) throw std::runtime_error("basin: no period-1 gait near the printed fixed point for these parameters");
  std::vector<std::complex<double>> mu = dfc::controlled_multipliers(*lin, *s.control);
  if (!(std::abs(mu[0]) < 1.0))
    throw std::runtime_error("basin: the controlled period-1 gait is unstable for gain " +
                             format_number(s.control->gain) + " on " + std::string(dfc::to_string(s.control->state)) +
                             " (spectral radius " + format_number(std::abs(mu[0])) + ")");
  return {g, BasinClassifier(w, g.fp.x, s.basin, s.control), std::move(mu)};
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
  checked_count("basin resolution", res, ValueDomain::count(2, kMaxBasinRes));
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
std::vector<std::size_t> shard_indices(std::size_t n, const Shard& shard) {
  std::vector<std::size_t> idx;
  idx.reserve(n / static_cast<std::size_t>(shard.count) + 1);
  for (std::size_t i = static_cast<std::size_t>(shard.index); i < n; i += static_cast<std::size_t>(shard.count))
    idx.push_back(i);
  return idx;
}

std::vector<BasinPoint> classify_points(const BasinClassifier& c, const BasinGrid& g,
                                        const std::vector<std::size_t>& indices, unsigned threads,
                                        const ProgressFn& progress) {
  std::vector<BasinPoint> out(indices.size());
  parallel_for(indices.size(), threads, [&](std::size_t k) {
    out[k] = c.classify(g.point(indices[k]));
    if (progress) progress();
  });
  return out;
}

// ---------------------------------------------------------------------------------------------
std::vector<Vec3> fibonacci_sphere(int n) {
  std::vector<Vec3> u;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    u.emplace_back(r * std::cos(golden * k), r * std::sin(golden * k), z);
  }
  return u;
}

namespace {
constexpr int kBallRound = 4;  // marches per round with minimum_only
}  // namespace

void check_ball_options(const BallOptions& opt) {
  if (opt.directions < 1) throw std::invalid_argument("basin-ball: at least one direction");
  if (!(opt.march > 0.0) || !(opt.tolerance > 0.0) || !(opt.max_radius > opt.march))
    throw std::invalid_argument("basin-ball: march, tolerance and max_radius must be positive, max_radius > march");
  if (const double marches = std::ceil(opt.max_radius / opt.march); marches > kMaxBallMarches)
    throw ParameterError("basin-ball: --max-radius " + format_number(opt.max_radius) + " / --march " +
                         format_number(opt.march) + " = " + format_number(marches) +
                         " marches per direction, over the limit of " + format_number(kMaxBallMarches) +
                         "; give a larger --march");
  if (const double finest = kMinBallTolerance * opt.max_radius; opt.tolerance < finest)
    throw ParameterError("basin-ball: --tolerance " + format_number(opt.tolerance) +
                         " is finer than a double resolves at --max-radius " + format_number(opt.max_radius) +
                         "; give at least " + format_number(finest));
}

BallResult basin_ball(const BasinClassifier& c, const BallOptions& opt, unsigned threads, const ProgressFn& progress) {
  check_ball_options(opt);
  BallResult res;
  const auto dirs = fibonacci_sphere(opt.directions);
  res.directions.resize(dirs.size());
  const int marches = static_cast<int>(std::ceil(opt.max_radius / opt.march));  // at most kMaxBallMarches
  // A direction's march state between rounds: the last member radius and the next march index.
  struct March {
    double in = 0.0;
    int next = 1;
    bool done = false;
  };
  std::vector<March> state(dirs.size());
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    res.directions[k].direction = dirs[k];
    res.directions[k].exit = opt.max_radius;
  }
  // Marches direction k up to march index `last`, and bisects its first exit.
  auto advance = [&](std::size_t k, int last) {
    const Vec3& u = dirs[k];
    BallDirection& b = res.directions[k];
    March& m = state[k];
    double out = -1.0;
    BasinClass out_class = BasinClass::Basin;
    for (; m.next <= last; ++m.next) {
      const double r = std::min(opt.max_radius, m.next * opt.march);
      const BasinPoint p = c.classify(c.metric().along(u, r));
      if (p.cls != BasinClass::Basin) {
        out = r;
        out_class = p.cls;
        break;
      }
      m.in = r;
    }
    if (out > 0.0) {
      double in = m.in;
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
    m.done = out > 0.0 || m.next > marches;
    if (m.done && progress) progress();
  };
  std::vector<std::size_t> open(dirs.size());
  for (std::size_t k = 0; k < open.size(); ++k) open[k] = k;
  for (int last = opt.minimum_only ? kBallRound : marches; !open.empty(); last = std::min(marches, last + kBallRound)) {
    parallel_for(open.size(), threads, [&](std::size_t i) { advance(open[i], last); });
    // The minima over the directions that exited so far: the radius, then one per gauge.
    std::vector<double> best(1 + opt.gauges.size(), INFINITY);
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      if (!state[k].done || res.directions[k].exit_class == BasinClass::Basin) continue;
      best[0] = std::min(best[0], res.directions[k].exit);
      for (std::size_t g = 0; g < opt.gauges.size(); ++g)
        best[g + 1] = std::min(best[g + 1], res.directions[k].exit * opt.gauges[g](dirs[k], c.metric()));
    }
    std::vector<std::size_t> still;
    for (const std::size_t k : open) {
      if (state[k].done) continue;
      const double r = state[k].in;
      bool matters = !(r > best[0]);
      // A margin for the rounding of r · g(u) against the caller's own g(r u).
      for (std::size_t g = 0; g < opt.gauges.size() && !matters; ++g)
        matters = !(r * opt.gauges[g](dirs[k], c.metric()) > best[g + 1] * (1.0 + 1e-12));
      if (matters) {
        still.push_back(k);
      } else {
        res.directions[k].exit = r;
        res.directions[k].bounded = true;
        if (progress) progress();
      }
    }
    open = std::move(still);
  }
  res.radius = opt.max_radius;
  for (const auto& b : res.directions)
    if (b.exit < res.radius) {
      res.radius = b.exit;
      res.worst_direction = b.direction;
      res.worst_class = b.exit_class;
    }
  return res;
}

}  // namespace kneewalk::analysis
