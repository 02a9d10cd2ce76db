#pragma once
// The kneed biped's Poincaré map on the post-impact section (θ1, θ̇1, θ̇2), its fixed point,
// and the gait descriptors of Sections 5–6.
#include <optional>

#include <nlohmann/json_fwd.hpp>

#include "analysis/fixed_point.hpp"
#include "sim/walker.hpp"

namespace kneewalk::analysis {

struct MapStep {
  sim::StepResult step;
  std::optional<Vec3> next;  // set when the step was walked
};
MapStep poincare_map(const sim::Walker& w, const Vec3& section_state);
// The map integrated with `opt` instead of the walker's own options (sim::Walker::step).
MapStep poincare_map(const sim::Walker& w, const sim::SimOptions& opt, const Vec3& section_state);

// The map with its exact derivatives (sim::Walker::step_with_sensitivity); `d` is filled when
// the step was walked.
struct MapSensitivity {
  MapStep map;
  sim::StepSensitivity d;
};
MapSensitivity poincare_map_with_sensitivity(const sim::Walker& w, const Vec3& section_state, bool parameters);
MapSensitivity poincare_map_with_sensitivity(const sim::Walker& w, const sim::SimOptions& opt,
                                             const Vec3& section_state, bool parameters);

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
  sim::StepResult step;                         // the step from the fixed point (when converged)
  sim::Outcome failure = sim::Outcome::Walked;  // what stopped the search, if it failed
};
// Integration tolerance of the maps inside Newton: tight, so that the fixed point is good to
// Newton's residual (1e-11) and its exact Jacobian to ~1e-11.
constexpr double kNewtonTolerance = 1e-12;
// `w`'s options integrating at kNewtonTolerance, the knee work measured only when asked (it is not
// part of the map): the options every Newton search and every exact Jacobian passes to its maps.
sim::SimOptions newton_options(const sim::Walker& w, bool measure_work = false);

// Newton from `guess` on the exact Jacobian; when the map fails at the guess, the failing
// outcome is reported. The multipliers are the eigenvalues of the exact Jacobian.
GaitFixedPoint find_gait(const sim::Walker& w, const Vec3& guess, const NewtonOptions& opt = {});

// How the gait moves with the reference parameters p = (A_m, T_set, δ): the fixed point by the
// implicit-function theorem, ds*/dp = (I − ∂P/∂s)⁻¹ ∂P/∂p, and the descriptors q(s, p) along
// it, dq/dp = ∂q/∂p + ∂q/∂s ds*/dp. Columns: A_m [rad], T_set [s], δ [s].
struct GaitSensitivities {
  Eigen::Matrix3d fixed_point = Eigen::Matrix3d::Zero();  // rows θ1, θ̇1, θ̇2
  Eigen::RowVector3d step_period = Eigen::RowVector3d::Zero();
  Eigen::RowVector3d step_length = Eigen::RowVector3d::Zero();
  Eigen::RowVector3d speed = Eigen::RowVector3d::Zero();
  Eigen::RowVector3d specific_resistance = Eigen::RowVector3d::Zero();
  Eigen::RowVector3d clearance = Eigen::RowVector3d::Zero();  // as GaitDescriptors::clearance
};
// nullopt when the gait is not converged or its step fails.
std::optional<GaitSensitivities> gait_sensitivities(const sim::Walker& w, const GaitFixedPoint& g);

// The gait as `kneewalk fixed-point --json` prints it and Python's GaitFixedPoint.to_dict()
// returns it: the state, multipliers, descriptors, Newton's record and, when given, the
// sensitivities in (Am, Tset, delta).
nlohmann::json gait_json(const GaitFixedPoint& g, const GaitDescriptors& d, const GaitSensitivities* sens = nullptr);

// Settles a gait by walking from `start` up to `steps` steps, then polishes it with Newton.
GaitFixedPoint settle_and_find_gait(const sim::Walker& w, const Vec3& start, int steps, const NewtonOptions& opt = {});

// The one recipe every front end uses to find a gait: Newton from `guess`, and when it does not
// converge there, Newton again after walking `settle` steps from the guess.
GaitFixedPoint locate_gait(const sim::Walker& w, const Vec3& guess, int settle);

}  // namespace kneewalk::analysis
