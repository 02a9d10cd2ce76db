#pragma once
// Simulation of Section 4's double pendulum: knee actuated by eq. (3) during the first half
// cycle, locked at T_set (knee impact, Appendix B.1), then swinging passively.
#include <vector>

#include "model/double_pendulum.hpp"
#include "sim/event_integrator.hpp"

namespace kneewalk::sim {

struct PendulumSample {
  double t, th2, th3, dth2, dth3, energy, torque, pivot_to_com;
};

struct PendulumRun {
  std::vector<PendulumSample> samples;
  double energy_start = 0.0;
  double energy_at_lock = 0.0;   // just before the knee lock
  double knee_lock_loss = 0.0;   // kinetic energy lost at the lock
  double energy_end = 0.0;
};

// Starts at rest with θ2 = θ3 = theta0 (t = 0 as in Section 4); samples every dt up to t_end.
PendulumRun simulate_double_pendulum(const KneedBiped& model, const ReferenceParams& ref, double theta0,
                                     double t_end, double dt, const Tolerances& tol = {});

}  // namespace kneewalk::sim
