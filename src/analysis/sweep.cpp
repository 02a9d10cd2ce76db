#include "analysis/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

#include "analysis/parallel.hpp"
#include "model/fields.hpp"

namespace kneewalk::analysis {

std::string_view to_string(SweepParam p) {
  switch (p) {
    case SweepParam::Am: return "Am";
    case SweepParam::Delta: return "delta";
    case SweepParam::A2: return "a2";
  }
  return "unknown";
}

std::optional<SweepParam> parse_sweep_param(std::string_view name) {
  if (name == "Am") return SweepParam::Am;
  if (name == "delta") return SweepParam::Delta;
  if (name == "a2") return SweepParam::A2;
  return std::nullopt;
}

double param_value(SweepParam p, const BipedParams& b, const ReferenceParams& r) {
  switch (p) {
    case SweepParam::Am: return r.Am;
    case SweepParam::Delta: return r.delta;
    case SweepParam::A2: return b.a2;
  }
  return 0.0;
}

void set_param(SweepParam p, double v, BipedParams& b, ReferenceParams& r) {
  switch (p) {
    case SweepParam::Am: r.Am = v; break;
    case SweepParam::Delta: r.delta = v; break;
    case SweepParam::A2: b = with_thigh_length(b, v); break;
  }
}

std::vector<double> sweep_grid(double from, double to, double step) {
  if (!std::isfinite(step) || !(step > 0.0)) throw std::invalid_argument("sweep step must be positive and finite");
  if (!std::isfinite(from) || !std::isfinite(to)) throw std::invalid_argument("sweep range must be finite");
  if (to < from)
    throw std::invalid_argument("sweep range is empty: it ends at " + format_number(to) + ", below its start " +
                                format_number(from));
  const double n = std::floor((to - from) / step + 1e-3);
  if (n > 1e6) throw std::invalid_argument("sweep grid too large (more than a million values)");
  std::vector<double> g;
  for (long i = 0; i <= static_cast<long>(n); ++i) {
    // Rounded to 1e-12 so that 1.0 + 7 * 0.01 is written as 1.07, not 1.0700000000000001.
    g.push_back(std::round((from + i * step) * 1e12) / 1e12);
  }
  return g;
}

namespace {

sim::SimOptions sim_options(const ContinuationOptions& opt) {
  sim::SimOptions so;
  so.scuffing = opt.scuffing;
  so.measure_work = true;
  return so;
}

double distance(const Vec3& a, const Vec3& b) { return (a - b).cwiseAbs().maxCoeff(); }

void orbit_means(const BipedParams& b, SweepValue& v, const std::vector<sim::StepResult>& steps) {
  double T = 0, L = 0, W = 0;
  for (const auto& s : steps) {
    T += s.duration;
    L += s.hip_advance;
    W += s.knee_work;
  }
  v.mean_period = T / steps.size();
  v.mean_speed = T > 0 ? L / T : 0;
  v.mean_specific_resistance = v.mean_speed > 0 ? (W / T) / (b.total_mass() * b.g * v.mean_speed) : 0;
}

}  // namespace

SweepValue sweep_value(const BipedParams& b, const ReferenceParams& r, const Vec3& start,
                       const std::optional<Vec3>& fp_guess, const ContinuationOptions& opt) {
  SweepValue v;
  v.R = b.R;
  v.computed = true;
  const sim::Walker w(b, r, sim_options(opt));

  // The period-1 fixed point: continued from the previous one, else from the start state.
  if (opt.fixed_points) {
    std::vector<Vec3> guesses;
    if (fp_guess) guesses.push_back(*fp_guess);
    guesses.push_back(start);
    for (const Vec3& g : guesses) {
      const GaitFixedPoint fp = find_gait(w, g);
      if (!fp.fp.converged) continue;
      v.fp_converged = true;
      v.fp_state = fp.fp.x;
      v.fp_gait = describe(b, fp.step);
      v.multipliers = fp.fp.multipliers;
      if (opt.control) {
        const auto lin = dfc::linearise(w, fp.fp.x);
        v.multipliers = lin ? dfc::controlled_multipliers(*lin, *opt.control) : std::vector<std::complex<double>>{};
      }
      break;
    }
  }
  // A stable fixed point is the attractor the walk settles on: reaching it within
  // settle_to_fixed_point counts as settled, which spares the critical slowing down next to a
  // period doubling (a multiplier near −1) most of its steps.
  const bool stable_fp = v.fp_converged && !v.multipliers.empty() && std::abs(v.multipliers[0]) < 1.0;

  // Continuation: walk until the section states repeat with some period p ≤ max_period.
  std::vector<Vec3> xs{start};
  std::deque<sim::StepResult> recent;
  const int P = std::max(1, opt.max_period);
  auto take_orbit = [&](int p) {
    std::vector<sim::StepResult> orbit(recent.end() - p, recent.end());
    orbit_means(b, v, orbit);
    // Points of the orbit closer than branch_separation are one branch: a period-1 gait that
    // converges with a multiplier near −1 alternates about its fixed point and would pass the
    // period-2 test before the period-1 one.
    for (const auto& o : orbit) {
      const Vec3 x = sim::to_section(o.start);
      const bool known = std::any_of(v.branches.begin(), v.branches.end(), [&](const BranchPoint& q) {
        return distance(q.state, x) < opt.branch_separation;
      });
      if (!known) v.branches.push_back({x, describe(b, o)});
    }
    std::sort(v.branches.begin(), v.branches.end(),
              [](const BranchPoint& a, const BranchPoint& c) { return a.gait.step_period < c.gait.step_period; });
  };
  for (int n = 0; n < opt.max_steps && !v.settled; ++n) {
    // Under control, step n's amplitude from x_n and x_{n−1} (x_{−1} = x_0).
    const Vec3& prev = xs[xs.size() > 1 ? xs.size() - 2 : 0];
    sim::StepResult s = opt.control ? dfc::controlled_step(w, *opt.control, xs.back(), prev).map.step
                                    : w.step(sim::from_section(xs.back()));
    v.steps = n + 1;
    if (s.outcome != sim::Outcome::Walked) {
      v.outcome = s.outcome;
      break;
    }
    xs.push_back(sim::to_section(s.next));
    recent.push_back(std::move(s));
    if (static_cast<int>(recent.size()) > P) recent.pop_front();
    const int m = static_cast<int>(xs.size()) - 1;  // index of the newest state
    if (stable_fp && distance(xs[m], v.fp_state) < opt.settle_to_fixed_point) {
      v.settled = true;
      take_orbit(1);
      break;
    }
    for (int p = 1; p <= P && 2 * p <= m; ++p) {
      bool repeats = true;
      for (int k = 0; k < p && repeats; ++k) repeats = distance(xs[m - k], xs[m - k - p]) < opt.settle_tolerance;
      if (!repeats) continue;
      v.settled = true;
      take_orbit(p);
      break;
    }
  }
  // An unsettled walk keeps its last steps as a record of where it wandered.
  if (!v.settled && v.outcome == sim::Outcome::Walked && !recent.empty()) take_orbit(static_cast<int>(recent.size()));
  v.end_state = xs.back();
  return v;
}

std::string SweepValue::status() const {
  if (!computed) return "not-computed";
  if (outcome != sim::Outcome::Walked) return std::string(sim::to_string(outcome));
  return settled ? "walked" : "unsettled";
}

std::optional<Vec3> initial_state(const BipedParams& b, const ReferenceParams& r, const ContinuationOptions& opt) {
  ContinuationOptions o = opt;
  o.fixed_points = false;
  const SweepValue v = sweep_value(b, r, paper_fixed_point(), std::nullopt, o);
  if (!v.convergent()) return std::nullopt;
  return v.branches[0].state;
}

std::optional<double> crossing_minus_one(double a, const std::vector<std::complex<double>>& ma, double b,
                                         const std::vector<std::complex<double>>& mb) {
  auto most_negative_real = [](const std::vector<std::complex<double>>& m) {
    double lo = std::numeric_limits<double>::infinity();
    for (auto z : m)
      if (std::abs(z.imag()) < 1e-9) lo = std::min(lo, z.real());
    return lo;
  };
  const double fa = most_negative_real(ma) + 1.0, fb = most_negative_real(mb) + 1.0;
  if (!std::isfinite(fa) || !std::isfinite(fb)) return std::nullopt;
  if (!(fa > 0.0 && fb <= 0.0)) return std::nullopt;
  return a + (b - a) * fa / (fa - fb);
}

RadiusSummary summarize(double R, const std::vector<double>& grid, std::size_t s, const std::vector<SweepValue>& vals) {
  RadiusSummary out;
  out.R = R;
  if (grid.empty() || !vals[s].convergent()) return out;
  out.any = true;
  // The range is the run of values around the start that kept walking; a walk that did not
  // settle within max_steps (critical slowing down at a period doubling) does not end it.
  auto walking = [&](std::size_t i) { return vals[i].computed && vals[i].outcome == sim::Outcome::Walked; };
  std::size_t lo = s, hi = s;
  while (lo > 0 && walking(lo - 1)) --lo;
  while (hi + 1 < grid.size() && walking(hi + 1)) ++hi;
  const std::size_t lo_walk = lo, hi_walk = hi;
  while (!vals[lo].convergent()) ++lo;
  while (!vals[hi].convergent()) --hi;
  if (lo_walk > 0)
    out.lower = {true, grid[lo], grid[lo_walk - 1], vals[lo_walk - 1].status()};
  else
    out.lower = {false, grid[lo], grid[lo], "grid end"};
  if (hi_walk + 1 < grid.size())
    out.upper = {true, grid[hi], grid[hi_walk + 1], vals[hi_walk + 1].status()};
  else
    out.upper = {false, grid[hi], grid[hi], "grid end"};

  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = lo; i <= hi; ++i) {
    if (vals[i].convergent() && vals[i].mean_specific_resistance < best) {
      best = vals[i].mean_specific_resistance;
      out.optimum = grid[i];
    }
  }
  out.optimum_mu = best;
  // Period doublings (and their reversals): a real multiplier of the period-1 fixed point
  // crossing −1 between neighbouring grid values, in either direction.
  for (std::size_t i = lo_walk; i < hi_walk; ++i) {
    if (!vals[i].fp_converged || !vals[i + 1].fp_converged) continue;
    auto c = crossing_minus_one(grid[i], vals[i].multipliers, grid[i + 1], vals[i + 1].multipliers);
    if (!c) c = crossing_minus_one(grid[i + 1], vals[i + 1].multipliers, grid[i], vals[i].multipliers);
    if (c) out.period_doublings.push_back(*c);
  }
  for (std::size_t i = lo; i <= hi; ++i)
    if (vals[i].convergent() && vals[i].period() >= 2) {
      out.first_period2 = grid[i];
      break;
    }
  return out;
}

SweepResult run_sweep(const SweepSpec& spec, const ProgressFn& progress) {
  SweepResult res;
  res.spec = spec;
  res.grid = sweep_grid(spec.from, spec.to, spec.step);
  const std::size_t n = res.grid.size();
  const double nominal = param_value(spec.param, spec.base, spec.ref);
  std::size_t s = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (std::abs(res.grid[i] - nominal) < std::abs(res.grid[s] - nominal)) s = i;
  res.start_index = s;
  const std::size_t nr = spec.radii.size();
  res.values.assign(nr, std::vector<SweepValue>(n));

  auto model_at = [&](std::size_t r, double value, BipedParams& b, ReferenceParams& ref) {
    b = spec.base;
    b.R = spec.radii[r];
    ref = spec.ref;
    set_param(spec.param, value, b, ref);
  };
  // Models are validated up front, so that a bad range fails before any work.
  for (std::size_t r = 0; r < nr; ++r)
    for (double v : {res.grid.front(), res.grid.back()}) {
      BipedParams b;
      ReferenceParams ref;
      model_at(r, v, b, ref);
      b.validate();
      ref.validate();
    }

  // Stage 1 (parallel over radii): a settled gait at the start value of each radius.
  std::vector<std::optional<Vec3>> seeds(nr);
  std::vector<SweepValue> starts(nr);
  const unsigned threads = thread_count(spec.threads);
  parallel_for(nr, threads, [&](std::size_t r) {
    BipedParams b;
    ReferenceParams ref;
    model_at(r, res.grid[s], b, ref);
    ContinuationOptions o = spec.continuation;
    seeds[r] = initial_state(b, ref, o);
  });

  // Stage 2 (parallel over segments): from the start value up, and from just below it down.
  struct Segment {
    std::size_t r;
    bool up;
  };
  std::vector<Segment> segs;
  for (std::size_t r = 0; r < nr; ++r) {
    segs.push_back({r, true});
    if (s > 0) segs.push_back({r, false});
  }
  // Longest segments first: with few threads they would otherwise finish last.
  std::stable_sort(segs.begin(), segs.end(),
                   [&](const Segment& a, const Segment& b) { return (a.up ? n - s : s) > (b.up ? n - s : s); });
  std::vector<std::optional<Vec3>> up_fp(nr);  // fixed point at the start value, for the down segment
  parallel_for(segs.size(), threads, [&](std::size_t k) {
    const Segment seg = segs[k];
    auto& row = res.values[seg.r];
    const long step = seg.up ? 1 : -1;
    long i = seg.up ? static_cast<long>(s) : static_cast<long>(s) - 1;
    const long end = seg.up ? static_cast<long>(n) : -1;
    std::optional<Vec3> state = seeds[seg.r];  // last settled state of this segment
    std::optional<Vec3> fp;
    int failures = 0;
    for (; i != end; i += step) {
      SweepValue& v = row[i];
      v.R = spec.radii[seg.r];
      v.value = res.grid[i];
      if (!state || failures >= spec.continuation.max_failures) {
        if (progress) progress();
        continue;  // not computed
      }
      BipedParams b;
      ReferenceParams ref;
      model_at(seg.r, res.grid[i], b, ref);
      v = sweep_value(b, ref, *state, fp, spec.continuation);
      v.value = res.grid[i];
      // The next value starts from the end of this walk (a point of the settled orbit, or of
      // an unsettled walk that kept walking); a failed walk leaves the last good state.
      if (v.outcome == sim::Outcome::Walked) state = v.end_state;
      failures = v.convergent() ? 0 : failures + 1;
      if (v.fp_converged) fp = v.fp_state;
      if (progress) progress();
    }
  });

  for (std::size_t r = 0; r < nr; ++r) res.summary.push_back(summarize(spec.radii[r], res.grid, s, res.values[r]));
  return res;
}

}  // namespace kneewalk::analysis
