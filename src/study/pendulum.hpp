#pragma once
// Section 4's double pendulum (Figs. 6–8, `kneewalk video --subject pendulum`, Python's
// double_pendulum()): Table I's swing leg hanging from a fixed hip, from rest at θ2 = θ3 = θ0,
// its knee bent by eq. (3) until T_set and then locked. The section's values live here, once.
#include "model/params.hpp"
#include "sim/double_pendulum.hpp"

namespace kneewalk::study::pendulum {

struct Config {
  BipedParams params;                                           // Table I
  ReferenceParams ref{.Am = 1.2, .Tset = 1.0, .delta = 0.0};  // Section 4: T_set = 1 s, no delay
  double theta0 = 0.4;  // [rad] the initial angle of both segments
  double t_end = 3.0;   // [s]
  double dt = 0.002;    // [s] sample step
};

// Throws ParameterError for impossible parameters.
sim::PendulumRun run(const Config& c);

}  // namespace kneewalk::study::pendulum
