#pragma once
// The kneed biped's Poincaré map on the post-impact section (θ1, θ̇1, θ̇2), its fixed point,
// and the gait descriptors of Sections 5–6.
#include <optional>

#include "analysis/fixed_point.hpp"
#include "sim/walker.hpp"

namespace kneewalk::analysis {

struct MapStep {
  sim::StepResult step;
  std::optional<Vec3> next;  // set when the step was walked
};
MapStep poincare_map(const sim::Walker& w, const Vec3& section_state);

// The printed fixed point of Section 6.3 (A_m = 1.2, T_set = 0.8, δ = 0.2, Table I).
inline Vec3 paper_fixed_point() { return {-0.2548, 1.0992, 0.9299}; }

struct GaitDescriptors {
  double step_period = 0.0;          // T [s]
  double step_length = 0.0;          // hip advance per step [m]
  double speed = 0.0;                // V̄ = step length / T [m/s]
  double specific_resistance = 0.0;  // μ of eq. (14)
  double clearance = 0.0;            // swing-foot height when it passes the stance foot [m]
  double min_clearance = 0.0;        // lowest mid-swing dip of the swing foot [m]
  double knee_work = 0.0;            // ∫|u_K (θ̇2 − θ̇3)| dt per step [J]
  double impact_loss = 0.0;          // kinetic energy lost at heel strike [J]
  bool scuffed = false;
};
GaitDescriptors describe(const BipedParams& p, const sim::StepResult& s);

struct GaitFixedPoint {
  FixedPoint<3> fp;
  sim::StepResult step;  // the step from the fixed point (when converged)
  sim::Outcome failure = sim::Outcome::Walked;  // what stopped the search, if it failed
};
// Integration tolerance of the maps inside Newton: tight, so that finite differences of the map
// give a Jacobian good to ~1e-8.
constexpr double kNewtonTolerance = 1e-12;

// Newton from `guess`; when the map fails at the guess, the failing outcome is reported.
GaitFixedPoint find_gait(const sim::Walker& w, const Vec3& guess, const NewtonOptions& opt = {});

// Settles a gait by walking from `start` up to `steps` steps, then polishes it with Newton.
GaitFixedPoint settle_and_find_gait(const sim::Walker& w, const Vec3& start, int steps,
                                    const NewtonOptions& opt = {});

}  // namespace kneewalk::analysis
