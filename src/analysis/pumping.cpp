#include "analysis/pumping.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/params.hpp"
#include "sim/event_integrator.hpp"

namespace kneewalk::analysis {

namespace {
using State = std::array<double, 2>;  // (θ, θ̇)

double amplitude_cosine(double l_long, double l_short, double theta0) {
  return 1.0 - std::pow(l_long / l_short, 3) * (1.0 - std::cos(theta0));
}
}  // namespace

void PumpingParams::validate() const {
  if (!(l_short > 0.0)) throw ParameterError("pumping: l_short must be positive");
  if (!(l_long > l_short)) throw ParameterError("pumping: l_long must exceed l_short");
  if (!(theta0 > 0.0 && theta0 < std::numbers::pi)) throw ParameterError("pumping: theta0 must lie in (0, π)");
  if (!(mass > 0.0) || !(g > 0.0)) throw ParameterError("pumping: mass and g must be positive");
  if (!(amplitude_cosine(l_long, l_short, theta0) > -1.0))
    throw ParameterError("pumping: the short arc would go over the top (θD ≥ π)");
}

double pendulum_point_energy(const PumpingParams& p, double length, double theta, double dtheta) {
  return 0.5 * p.mass * length * length * dtheta * dtheta - p.mass * p.g * length * std::cos(theta);
}

double pumped_amplitude(double l_long, double l_short, double theta0) {
  return std::acos(amplitude_cosine(l_long, l_short, theta0));
}

PumpingCycle optimal_pumping_cycle(const PumpingParams& p, double dt, const sim::Tolerances& tol) {
  p.validate();
  if (!(dt > 0.0)) throw ParameterError("pumping: dt must be positive");
  PumpingCycle out;
  auto point = [&](double t, const State& y, double length) {
    return PendulumPoint{t, y[0], y[1], length, pendulum_point_energy(p, length, y[0], y[1])};
  };
  long next_sample = 1;  // samples on the global grid k dt, strictly between the events

  // One arc of length `length` from y0 at t0 until witness(y) crosses zero in direction `dir`.
  auto arc = [&](const State& y0, double t0, double length, auto witness, sim::Crossing dir) {
    auto flow = [&](const State& y, State& dy, double) { dy = {y[1], -p.g / length * std::sin(y[0])}; };
    auto on_event = [](int, double, const State&) { return true; };
    auto observer = [&](double, double tb, auto& interp) {
      for (; next_sample * dt < tb; ++next_sample) {
        const double t = next_sample * dt;
        if (t <= t0) continue;
        State y;
        interp(t, y);
        out.path.push_back(point(t, y, length));
      }
    };
    // Any swing below the top ends within a few periods; the bound only guards against a bug.
    const double t_limit = t0 + 100.0 * std::sqrt(length / p.g);
    const auto end = sim::integrate_segment(
        flow, y0, t0, t_limit, [&](double, const State& y) { return std::array{witness(y)}; }, std::array{dir},
        on_event, observer, tol);
    if (end.event != 0) throw std::runtime_error("pumping: the arc did not reach its end event");
    return end;
  };

  const double ratio = p.l_long / p.l_short;
  const State a{-p.theta0, 0.0};
  out.points[0] = point(0.0, a, p.l_long);
  out.path.push_back(out.points[0]);
  const auto b = arc(
      a, 0.0, p.l_long, [](const State& y) { return y[0]; }, sim::Crossing::Up);
  out.points[1] = point(b.t, b.y, p.l_long);
  // Instantaneous shortening at B: m l² θ̇ is kept (the pull is radial, no torque about the pivot).
  const State c{b.y[0], b.y[1] * ratio * ratio};
  out.points[2] = point(b.t, c, p.l_short);
  out.path.push_back(out.points[1]);
  out.path.push_back(out.points[2]);
  const auto d = arc(
      c, b.t, p.l_short, [](const State& y) { return y[1]; }, sim::Crossing::Down);
  out.points[3] = point(d.t, d.y, p.l_short);
  out.points[4] = point(d.t, d.y, p.l_long);
  out.path.push_back(out.points[3]);
  out.path.push_back(out.points[4]);
  return out;
}

double pumping_gain(const PumpingParams& p, double shorten_offset, double lengthen_offset, const sim::Tolerances& tol) {
  p.validate();
  // Integrates one length from y0 at t0 until witness(t, y) crosses zero upward.
  auto run = [&](const State& y0, double t0, double length, auto witness) {
    auto flow = [&](const State& y, State& dy, double) { dy = {y[1], -p.g / length * std::sin(y[0])}; };
    auto on_event = [](int, double, const State&) { return true; };
    auto observer = [](double, double, auto&) {};
    const double t_limit = t0 + 100.0 * std::sqrt(length / p.g);
    const auto end = sim::integrate_segment(
        flow, y0, t0, t_limit, [&](double t, const State& y) { return std::array{witness(t, y)}; },
        std::array{sim::Crossing::Up}, on_event, observer, tol);
    if (end.event != 0) throw std::runtime_error("pumping: the arc did not reach its switch");
    return end;
  };
  const double ratio = p.l_long / p.l_short;
  const State a{-p.theta0, 0.0};
  const double t_b = run(a, 0.0, p.l_long, [](double, const State& y) { return y[0]; }).t;
  const double t_short = t_b + shorten_offset;
  if (!(t_short > 0.0)) throw ParameterError("pumping: shortening before the release");
  const auto s = run(a, 0.0, p.l_long, [&](double t, const State&) { return t - t_short; });
  const State c{s.y[0], s.y[1] * ratio * ratio};
  const double t_d = run(c, t_short, p.l_short, [](double, const State& y) { return -y[1]; }).t;
  const double t_long = t_d + lengthen_offset;
  if (!(t_long > t_short)) throw ParameterError("pumping: lengthening before the shortening");
  const auto e = run(c, t_short, p.l_short, [&](double t, const State&) { return t - t_long; });
  // Lengthening keeps the angular momentum m l² θ̇.
  const State after{e.y[0], e.y[1] / (ratio * ratio)};
  return pendulum_point_energy(p, p.l_long, after[0], after[1]) - pendulum_point_energy(p, p.l_long, a[0], a[1]);
}

}  // namespace kneewalk::analysis
