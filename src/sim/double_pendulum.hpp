#pragma once
// Simulation of Section 4's double pendulum: knee actuated by eq. (3) during the first half
// cycle, locked at T_set (knee impact, Appendix B.1), then swinging passively.
#include <array>
#include <vector>

#include "model/double_pendulum.hpp"
#include "sim/hybrid.hpp"

namespace kneewalk::sim {

struct PendulumSample {
  double t, th2, th3, dth2, dth3, energy, torque, pivot_to_com;
};

struct PendulumRun {
  std::vector<PendulumSample> samples;
  double energy_start = 0.0;
  double energy_at_lock = 0.0;  // just before the knee lock
  double knee_lock_loss = 0.0;  // kinetic energy lost at the lock
  double energy_end = 0.0;
};

// The double pendulum as a hybrid system (sim/hybrid.hpp): state (θ2, θ̇2), θ3 = θ2 + f(t);
// phases end at δ and T_set (kinks of f‴), the knee locks at T_set, no witness ends the run
// before t_end.
class PendulumSystem {
 public:
  using State = std::array<double, 2>;
  using Record = PendulumRun;
  static constexpr std::array<WitnessSpec, 0> witness_specs{};

  PendulumSystem(const KneedBiped& model, const ReferenceParams& ref, double t_end, const Tolerances& tol)
      : model_(model), ref_(ref), t_end_(t_end), tol_(tol) {}

  void flow(const State& y, State& dy, double t) const;
  std::array<double, 0> witnesses(double, const State&) const { return {}; }
  bool on_event(int, double, const State&, Record&) const { return false; }
  std::array<double, 3> breaks() const;
  void at_break(double t, State& y, Record& rec) const;  // the knee lock at T_set
  const Tolerances& tolerances() const { return tol_; }

  // The knee-lock reset, callable alone: the full joint velocities (θ̇1, θ̇2, θ̇3) just after the
  // knee locks at time t, by the walker's eq. (18) with the stance leg at rest (θ1 = θ̇1 = 0).
  // The reference arrives with zero relative velocity, so the impulse vanishes up to rounding.
  Vec3 knee_lock(double t, const State& y) const;
  PendulumSample sample(double t, const State& y) const;

 private:
  const KneedBiped& model_;
  const ReferenceParams& ref_;
  double t_end_;
  const Tolerances& tol_;
};

// Starts at rest with θ2 = θ3 = theta0 (t = 0 as in Section 4); samples every dt up to t_end.
PendulumRun simulate_double_pendulum(const KneedBiped& model, const ReferenceParams& ref, double theta0, double t_end,
                                     double dt, const Tolerances& tol = {});

}  // namespace kneewalk::sim
