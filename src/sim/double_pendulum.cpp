#include "sim/double_pendulum.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/hybrid_step.hpp"

namespace kneewalk::sim {

void PendulumSystem::flow(const State& y, State& dy, double t) const {
  dy = {y[1], pendulum_motion(model_, y[0], y[1], knee_reference(ref_, t)).ddth2};
}

std::array<double, 3> PendulumSystem::breaks() const {
  return {std::min(ref_.delta, t_end_), std::min(ref_.Tset, t_end_), t_end_};
}

Vec3 PendulumSystem::knee_lock(double t, const State& y) const {
  const KneeReference f = knee_reference(ref_, t);
  return knee_impact(model_, full_angles(0.0, y[0], f.f), {0.0, y[1], y[1] + f.df});
}

void PendulumSystem::at_break(double t, State& y, Record& run) const {
  if (t != ref_.Tset) return;
  const KneeReference f = knee_reference(ref_, t);
  const Vec3 th = full_angles(0.0, y[0], f.f), dth{0.0, y[1], y[1] + f.df};
  run.energy_at_lock = pendulum_energy(model_, y[0], y[1], f);
  const Vec3 after = knee_lock(t, y);
  run.knee_lock_loss = kinetic_energy(model_, th, dth) - kinetic_energy(model_, th, after);
  y[1] = after[1];
}

PendulumSample PendulumSystem::sample(double t, const State& y) const {
  const KneeReference f = knee_reference(ref_, t);
  return {t,
          y[0],
          y[0] + f.f,
          y[1],
          y[1] + f.df,
          pendulum_energy(model_, y[0], y[1], f),
          pendulum_motion(model_, y[0], y[1], f).u,
          pendulum_pivot_to_com(model_, y[0], f)};
}

PendulumRun simulate_double_pendulum(const KneedBiped& model, const ReferenceParams& ref, double theta0, double t_end,
                                     double dt, const Tolerances& tol) {
  using State = PendulumSystem::State;
  const PendulumSystem h(model, ref, t_end, tol);
  PendulumRun run;
  // Samples on the grid k dt (k counted, not accumulated), up to t_end.
  double next = 0.0;
  auto observer = [&](double, double tb, auto& interp) {
    for (; next <= tb + 1e-12 && next <= t_end + 1e-12; next = run.samples.size() * dt) {
      State s;
      interp(next, s);
      run.samples.push_back(h.sample(next, s));
    }
  };
  const State y0{theta0, 0.0};
  run.energy_start = pendulum_energy(model, y0[0], y0[1], knee_reference(ref, 0.0));
  const SegmentEnd<State> end = integrate_hybrid(h, y0, run, observer);
  if (end.stalled) throw std::runtime_error("double pendulum: integration stalled");
  const State& y = end.y;
  run.energy_end = pendulum_energy(model, y[0], y[1], knee_reference(ref, t_end));
  return run;
}

}  // namespace kneewalk::sim
