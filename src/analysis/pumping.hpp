#pragma once
// The optimal pumping cycle of Lavrovskii and Formalskii (Fig. 2): a point mass on a fixed pivot
// whose length switches instantly between l_long and l_short.
//   A -> B  released at rest at θ = −θ0 with the long length, swings down to the lowest point;
//   B -> C  shortened there: the angular momentum m l² θ̇ is kept, so θ̇ grows by (l_long/l_short)²;
//   C -> D  swings up the short arc until it comes to rest;
//   D -> E  lengthened at rest: a radial move, θ̇ = 0 is kept.
// Shortening at the bottom works against the centrifugal force and gravity; lengthening at rest
// gives back less (gravity only, tilted by θD), so each half swing gains energy and amplitude.
#include <array>
#include <vector>

#include "sim/integration.hpp"

namespace kneewalk::analysis {

struct PumpingParams {
  double l_long = 0.0;    // [m]
  double l_short = 0.0;   // [m], below l_long
  double theta0 = 0.0;    // release amplitude [rad]
  double mass = 1.0;      // [kg]
  double g = 9.81;        // [m/s^2]
  void validate() const;  // throws ParameterError, also when the pumped swing would go over the top
};

struct PendulumPoint {
  double t = 0.0;
  double theta = 0.0, dtheta = 0.0;
  double length = 0.0;
  double energy = 0.0;  // kinetic plus potential, the potential measured from the pivot
};

struct PumpingCycle {
  std::array<PendulumPoint, 5> points;  // A, B, C, D, E, located as events on the dense output
  // The whole path in order: A, the long arc every dt, B, C, the short arc every dt, D, E.
  std::vector<PendulumPoint> path;
};

double pendulum_point_energy(const PumpingParams& p, double length, double theta, double dtheta);

// Integrates θ̈ = −(g/l) sin θ on each arc; the arcs end at the events θ = 0 and θ̇ = 0.
PumpingCycle optimal_pumping_cycle(const PumpingParams& p, double dt, const sim::Tolerances& tol = {});

// The same half swing with the switches moved in time: shortened `shorten_offset` seconds after
// the bottom B (before it when negative), lengthened `lengthen_offset` seconds after the rest
// point D of the short arc. Returns the energy gained, E(after lengthening) − E(A). The optimal
// cycle is (0, 0); Section 3 says it maximizes the gain.
double pumping_gain(const PumpingParams& p, double shorten_offset, double lengthen_offset,
                    const sim::Tolerances& tol = {});

// Independent closed form from energy on the arcs and angular momentum at B -> C:
// 1 − cos θD = (l_long / l_short)³ (1 − cos θ0).
double pumped_amplitude(double l_long, double l_short, double theta0);

}  // namespace kneewalk::analysis
