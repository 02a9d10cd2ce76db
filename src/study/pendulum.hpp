#pragma once
// Section 4's double pendulum (Figs. 6–8, `kneewalk video --subject pendulum`, Python's
// double_pendulum()): Table I's swing leg hanging from a fixed hip, from rest at θ2 = θ3 = θ0,
// its knee bent by eq. (3) until T_set and then locked. The section's values live here, once;
// the samples are its dataset, the energies its sidecar, and the readings of Section 4's text
// (where the energy rises and falls, whether T_set ends the actuation within the first half
// cycle, how the gain depends on T_set) a second sidecar part.
#include <vector>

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

// --- Section 4's readings of a run ---------------------------------------------------------
struct EnergyReadingsConfig {
  std::vector<double> sensitivity_Tset;  // [s] the T_set values each rerun with, the rest of the run's config kept
};
struct TsetReading {
  double Tset = 0.0;         // [s]
  double energy_gain = 0.0;  // [J] over the rerun
  double half_cycle = 0.0;   // [s] the rerun's first half cycle (infinite when it never ends)
  bool within_first_half = false;
};
struct EnergyReadings {
  double energy_peak_flexion = 0.0;          // [J] at the end of bending
  double energy_rise_bending = 0.0;          // [J] from the start to the peak flexion
  double energy_change_stretching = 0.0;     // [J] from the peak flexion to the lock
  double pivot_to_com_change_bending = 0.0;  // [m]
  double half_cycle_time = 0.0;              // [s] the virtual pendulum's first half cycle
  bool actuated_within_first_half = false;   // T_set comes before it ends
  std::vector<TsetReading> Tset_sensitivity;
};
// Reruns the pendulum once per sensitivity T_set (each until at least 0.1 s past it).
EnergyReadings energy_readings(const EnergyReadingsConfig& c, const Result& r);
// energy_peak_flexion, energy_rise_bending, energy_change_stretching, pivot_to_com_change_bending,
// half_cycle_time, actuated_within_first_half and Tset_sensitivity: the keys beside sidecar(Result).
nlohmann::json sidecar(const EnergyReadings& e);

}  // namespace kneewalk::study::pendulum
