#include "sim/double_pendulum.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kneewalk::sim {

PendulumRun simulate_double_pendulum(const KneedBiped& model, const ReferenceParams& ref, double theta0,
                                     double t_end, double dt, const Tolerances& tol) {
  using State = std::array<double, 2>;
  auto flow = [&](const State& y, State& dy, double t) {
    dy = {y[1], pendulum_motion(model, y[0], y[1], knee_reference(ref, t)).ddth2};
  };
  auto no_witness = [](double, const State&) { return std::array<double, 0>{}; };
  PendulumRun run;
  double next = 0.0;
  auto sample = [&](double t, const State& y) {
    const KneeReference f = knee_reference(ref, t);
    run.samples.push_back({t, y[0], y[0] + f.f, y[1], y[1] + f.df, pendulum_energy(model, y[0], y[1], f),
                           pendulum_motion(model, y[0], y[1], f).u, pendulum_pivot_to_com(model, y[0], f)});
  };
  auto observer = [&](double, double tb, auto& interp) {
    for (; next <= tb + 1e-12 && next <= t_end + 1e-12; next = run.samples.size() * dt) {
      State s;
      interp(next, s);
      sample(next, s);
    }
  };
  const State y0{theta0, 0.0};
  run.energy_start = pendulum_energy(model, y0[0], y0[1], knee_reference(ref, 0.0));
  auto knee_lock = [&](double t, State& y) {
    if (t != ref.Tset) return;
    // Eq. (18), on the full velocities; the reference arrives at rest relative to the thigh.
    const KneeReference f = knee_reference(ref, t);
    const Vec3 th = full_angles(0.0, y[0], f.f), dth{0.0, y[1], y[1] + f.df};
    run.energy_at_lock = pendulum_energy(model, y[0], y[1], f);
    const Vec3 after = knee_impact(model, th, dth);
    run.knee_lock_loss = kinetic_energy(model, th, dth) - kinetic_energy(model, th, after);
    y[1] = after[1];
  };
  const std::array<double, 3> breaks{std::min(ref.delta, t_end), std::min(ref.Tset, t_end), t_end};
  const SegmentEnd<State> end =
      integrate_piecewise(flow, y0, breaks, no_witness, std::array<Crossing, 0>{},
                          [](int, double, const State&) { return false; }, observer, knee_lock, tol);
  if (end.stalled) throw std::runtime_error("double pendulum: integration stalled");
  const State& y = end.y;
  run.energy_end = pendulum_energy(model, y[0], y[1], knee_reference(ref, t_end));
  return run;
}

}  // namespace kneewalk::sim
