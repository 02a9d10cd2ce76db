#include "analysis/bifurcation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kneewalk::analysis::bif {

namespace {

double distance(const Vec3& a, const Vec3& b) { return (a - b).cwiseAbs().maxCoeff(); }

sim::Walker walker_at(const BipedParams& b, const ReferenceParams& r, SweepParam param, double value,
                      const sim::SimOptions& so) {
  BipedParams bb = b;
  ReferenceParams rr = r;
  set_param(param, value, bb, rr);
  return sim::Walker(bb, rr, so);
}

// The walk of one orbit-diagram value from `start`; the state where it stopped goes to `end`.
OrbitValue orbit_value(const sim::Walker& w, double value, const Vec3& start, const OrbitOptions& opt, Vec3& end) {
  OrbitValue v;
  v.value = value;
  v.computed = true;
  dfc::Vec6 z;
  z << start, start;
  auto fail = [&](sim::Outcome o) {
    v.outcome = o;
    v.points.clear();
    return v;
  };
  for (int k = 0; k < opt.transient; ++k) {
    const dfc::ControlledStep st = dfc::controlled_step(w, opt.control, z.head<3>(), z.tail<3>());
    if (!st.map.next) return fail(st.map.step.outcome);
    ++v.steps;
    z << *st.map.next, z.head<3>();
    end = z.head<3>();
  }
  // The recorded steps carry their Jacobians: the tangent vector's growth, renormalised every
  // step, gives the largest Lyapunov exponent of the (augmented) map. The first quarter of them
  // only turns the tangent vector towards the most expanding direction and is not counted.
  dfc::Vec6 tangent = dfc::Vec6::Ones().normalized();
  double log_growth = 0.0;
  const int align = opt.record / 4;
  for (int k = 0; k < opt.record; ++k) {
    v.points.push_back(z.head<3>());
    const auto m = dfc::controlled_map_with_jacobian(w, opt.control, z);
    if (!m) return fail(dfc::controlled_step(w, opt.control, z.head<3>(), z.tail<3>()).map.step.outcome);
    ++v.steps;
    tangent = m->jacobian * tangent;
    const double g = tangent.norm();
    if (k >= align) log_growth += std::log(g);
    tangent /= g;
    z = m->value;
    end = z.head<3>();
  }
  v.lyapunov = opt.record > align ? log_growth / (opt.record - align) : 0.0;
  return v;
}

double most_negative_real(const std::vector<std::complex<double>>& m) {
  double lo = std::numeric_limits<double>::infinity();
  for (auto z : m)
    if (std::abs(z.imag()) < 1e-9) lo = std::min(lo, z.real());
  return lo;
}

// The eigenvector of J for its real eigenvalue nearest −1.
Vec3 flip_direction(const Eigen::Matrix3d& J) {
  Eigen::EigenSolver<Eigen::Matrix3d> es(J);
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(es.eigenvalues()[i] + 1.0) < std::abs(es.eigenvalues()[best] + 1.0)) best = i;
  return es.eigenvectors().col(best).real().normalized();
}

}  // namespace

std::vector<OrbitValue> orbit_diagram(const BipedParams& b, const ReferenceParams& r, SweepParam param,
                                      const std::vector<double>& grid, const Vec3& start, const sim::SimOptions& so,
                                      const OrbitOptions& opt) {
  std::vector<OrbitValue> out(grid.size());
  if (grid.empty()) return out;
  const double nominal = param_value(param, b, r);
  std::size_t s = 0;
  for (std::size_t i = 1; i < grid.size(); ++i)
    if (std::abs(grid[i] - nominal) < std::abs(grid[s] - nominal)) s = i;
  for (const int dir : {+1, -1}) {
    Vec3 state = start;
    int failures = 0;
    for (long i = dir > 0 ? static_cast<long>(s) : static_cast<long>(s) - 1;
         i >= 0 && i < static_cast<long>(grid.size()) && failures < opt.max_failures; i += dir) {
      Vec3 end = state;
      out[i] = orbit_value(walker_at(b, r, param, grid[i], so), grid[i], state, opt, end);
      if (out[i].outcome == sim::Outcome::Walked) {
        failures = 0;
        state = end;
      } else {
        ++failures;
      }
    }
    for (auto& v : out)
      if (!v.computed) v.value = grid[&v - out.data()];
  }
  return out;
}

int orbit_period(const std::vector<Vec3>& points, double tol, int max_period) {
  if (points.empty()) return 0;
  for (int p = 1; p <= max_period; ++p) {
    bool repeats = static_cast<int>(points.size()) > p;
    for (std::size_t k = p; k < points.size() && repeats; ++k) repeats = distance(points[k], points[k - p]) < tol;
    if (repeats) return p;
  }
  return 0;
}

std::optional<PeriodicOrbit> find_orbit(const sim::Walker& w, const Vec3& guess, int period, sim::Outcome* failure) {
  const sim::SimOptions precise = newton_options(w);
  sim::Outcome last = sim::Outcome::Walked;
  auto PJ = [&](const Vec3& x) -> std::optional<MapValue<3>> {
    MapValue<3> out{x, Eigen::Matrix3d::Identity()};
    for (int k = 0; k < period; ++k) {
      const MapSensitivity m = poincare_map_with_sensitivity(w, precise, out.value, false);
      if (!m.map.next) {
        last = m.map.step.outcome;
        return std::nullopt;
      }
      out.value = *m.map.next;
      out.jacobian = m.d.next.leftCols<3>() * out.jacobian;
    }
    return out;
  };
  const FixedPoint<3> fp = newton_fixed_point_exact<3>(PJ, guess);
  if (failure) *failure = last;
  if (!fp.converged) return std::nullopt;
  PeriodicOrbit orb;
  orb.period = period;
  orb.jacobian = fp.jacobian;
  orb.multipliers = fp.multipliers;
  orb.residual = fp.residual;
  Vec3 x = fp.x;
  for (int k = 0; k < period; ++k) {
    orb.points.push_back(x);
    x = *poincare_map(w, precise, x).next;
  }
  return orb;
}

namespace {

// One branch of period n from (p0, x0) in steps of h up to p_end; it stops `after_flip` values
// beyond its first flip (none: -1), which `flip` receives.
Branch follow_branch(const BipedParams& b, const ReferenceParams& r, SweepParam param, const sim::SimOptions& so,
                     int period, double p0, const Vec3& x0, double h, double p_end, int after_flip,
                     const BranchOptions& opt, std::optional<Flip>& flip) {
  Branch br;
  br.period = period;
  Vec3 x = x0;
  int beyond = -1;
  const long n = static_cast<long>(std::floor((p_end - p0) / h + 1e-6));
  for (long i = 0; i <= n; ++i) {
    const double p = p0 + i * h;
    sim::Outcome why = sim::Outcome::Walked;
    const auto orb = find_orbit(walker_at(b, r, param, p, so), x, period, &why);
    if (!orb) {
      br.end = why == sim::Outcome::Walked ? "fold (Newton failed)" : std::string(sim::to_string(why));
      br.end_value = p;
      return br;
    }
    // A doubled orbit whose halves meet has merged back into the orbit it was born from (a
    // reversed flip): Newton on P^n would go on finding that orbit counted twice.
    if (period > 1 && distance(orb->points[0], orb->points[period / 2]) < 1e-7) {
      br.end = "merges into period " + std::to_string(period / 2);
      br.end_value = p;
      return br;
    }
    if (!br.values.empty() && !flip) {
      const BranchValue& prev = br.values.back();
      const double fa = most_negative_real(prev.orbit.multipliers) + 1.0;
      const double fb = most_negative_real(orb->multipliers) + 1.0;
      if (std::isfinite(fa) && std::isfinite(fb) && fa > 0.0 && fb <= 0.0) {
        // Regula falsi (Illinois) on the multiplier + 1, each trial continued from the nearer end.
        double a = prev.value, c = p, f_a = fa, f_c = fb;
        Vec3 xa = prev.orbit.points[0], xc = orb->points[0];
        int side = 0;
        for (int it = 0; it < 60 && std::abs(c - a) > opt.flip_tol; ++it) {
          const double m = (a * f_c - c * f_a) / (f_c - f_a);
          const auto om = find_orbit(walker_at(b, r, param, m, so), f_a < -f_c ? xa : xc, period);
          if (!om) break;
          const double fm = most_negative_real(om->multipliers) + 1.0;
          if (fm > 0.0) {
            a = m, f_a = fm, xa = om->points[0];
            if (side == +1) f_c /= 2;
            side = +1;
          } else {
            c = m, f_c = fm, xc = om->points[0];
            if (side == -1) f_a /= 2;
            side = -1;
          }
          if (std::abs(fm) < 1e-12) break;
        }
        const double pf = std::abs(f_a) < std::abs(f_c) ? a : c;
        flip = Flip{pf, period, std::abs(f_a) < std::abs(f_c) ? xa : xc};
        beyond = 0;
      }
    }
    br.values.push_back({p, *orb});
    x = orb->points[0];
    if (beyond >= 0 && after_flip >= 0 && beyond++ >= after_flip) {
      br.end = "flip";
      br.end_value = p;
      return br;
    }
  }
  br.end = "grid end";
  br.end_value = p0 + n * h;
  return br;
}

// The period-2n orbit just beyond a flip of the period-n orbit `near` at parameter p.
std::optional<PeriodicOrbit> switch_branch(const sim::Walker& w, const PeriodicOrbit& near, const BranchOptions& opt) {
  const int n = near.period;
  const Vec3 v = flip_direction(near.jacobian);
  auto genuine = [&](const std::optional<PeriodicOrbit>& o) {
    return o && distance(o->points[0], o->points[n]) > 1e-7;
  };
  for (double a : {1e-3, 3e-3, 1e-2, 3e-2, 1e-1}) {
    for (double sign : {1.0, -1.0}) {
      const auto o = find_orbit(w, near.points[0] + sign * a * v, 2 * n);
      if (genuine(o)) return o;
    }
  }
  // Newton found only the period-n orbit: let a walk from beside it settle first.
  Vec3 x = near.points[0] + 1e-3 * v;
  for (int k = 0; k < opt.settle_steps; ++k) {
    const MapStep m = poincare_map(w, x);
    if (!m.next) return std::nullopt;
    x = *m.next;
  }
  const auto o = find_orbit(w, x, 2 * n);
  return genuine(o) ? o : std::nullopt;
}

}  // namespace

Cascade follow_cascade(const BipedParams& b, const ReferenceParams& r, SweepParam param,
                       const std::vector<double>& grid, std::size_t start, const Vec3& start_state,
                       const sim::SimOptions& so, const BranchOptions& opt) {
  Cascade c;
  if (grid.size() < 2 || start >= grid.size()) return c;
  const double h = grid[1] - grid[0], p_end = grid.back();
  std::optional<Flip> flip;
  c.branches.push_back(follow_branch(b, r, param, so, 1, grid[start], start_state, h, p_end, -1, opt, flip));
  double step = h / 2;  // the period-2 branch's; then an eighth of the last flip interval
  while (flip && 2 * flip->period <= opt.max_period) {
    c.flips.push_back(*flip);
    const int n = flip->period;
    if (c.flips.size() >= 2) step = (c.flips.back().value - c.flips[c.flips.size() - 2].value) / 8;
    const double p = flip->value + step;
    if (p > p_end) break;
    const sim::Walker w = walker_at(b, r, param, p, so);
    const auto near = find_orbit(w, flip->point, n);
    if (!near) break;
    const auto born = switch_branch(w, *near, opt);
    if (!born) break;
    flip.reset();
    // Followed to its own flip and a few values past it: the cascade's next level starts there.
    c.branches.push_back(follow_branch(b, r, param, so, 2 * n, p, born->points[0], step, p_end, 3, opt, flip));
  }
  if (flip && std::none_of(c.flips.begin(), c.flips.end(), [&](const Flip& f) { return f.value == flip->value; }))
    c.flips.push_back(*flip);
  Branch& one = c.branches.front();
  if (start > 0 && !one.values.empty()) {
    // Below the start: drawn by its multipliers (dashed where unstable); a flip there starts no
    // branch of its own.
    std::optional<Flip> below;
    Branch down = follow_branch(b, r, param, so, 1, grid[start] - h, one.values.front().orbit.points[0], -h,
                                grid.front(), -1, opt, below);
    one.below = down.end;
    one.below_value = down.end_value;
    one.values.insert(one.values.begin(), down.values.rbegin(), down.values.rend());
  }
  for (std::size_t k = 1; k + 1 < c.flips.size(); ++k)
    c.ratios.push_back((c.flips[k].value - c.flips[k - 1].value) / (c.flips[k + 1].value - c.flips[k].value));
  return c;
}

}  // namespace kneewalk::analysis::bif
