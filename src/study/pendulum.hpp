#pragma once
// Section 4's double pendulum (Figs. 6–8, `kneewalk video --subject pendulum`, Python's
// double_pendulum()): Table I's swing leg hanging from a fixed hip, from rest at θ2 = θ3 = θ0,
// its knee bent by eq. (3) until T_set and then locked. The section's values live here, once;
// the samples are its dataset, the energies its sidecar.
#include <nlohmann/json_fwd.hpp>

#include "io/dataset.hpp"
#include "model/params.hpp"
#include "sim/double_pendulum.hpp"

namespace kneewalk::study::pendulum {

struct Config {
  BipedParams params;                                         // Table I
  ReferenceParams ref{.Am = 1.2, .Tset = 1.0, .delta = 0.0};  // Section 4: T_set = 1 s, no delay
  double theta0 = 0.4;                                        // [rad] the initial angle of both segments
  double t_end = 3.0;                                         // [s]
  double dt = 0.002;                                          // [s] sample step
};

struct Result {
  Config config;
  sim::PendulumRun run;  // the samples, and the energies at the start, at the lock and at the end
};

// Throws ParameterError for impossible parameters.
Result run(const Config& c);

// One row per sample: t, theta2, theta3, dtheta2, dtheta3, energy, torque, pivot_to_com, flexion.
io::Dataset to_dataset(const Result& r);
// The model, the reference, θ0 and the energies: at the start, at the lock, lost to it, at the
// end, and the gain over the run.
nlohmann::json sidecar(const Result& r);

}  // namespace kneewalk::study::pendulum
