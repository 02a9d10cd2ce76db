#pragma once
// The bifurcation picture beyond the paper: orbit diagrams of the walk along A_m or
// δ, the Newton branches of period 1, 2, 4, ... with their flips, the ratio of successive flip
// intervals and the largest Lyapunov exponent along the diagram.
//  - Orbit diagram: at each value, a walk continued from the previous value's last state,
//    `transient` steps dropped, then `record` post-impact section states kept, with the largest
//    Lyapunov exponent of the map over the last three quarters of those steps (exact Jacobians,
//    tangent vector renormalised every step; the first quarter aligns it). A walk that fails records its outcome; the next value starts from the last
//    good state.
//  - Branches: Newton on P^n (exact Jacobian, product of the steps') continued along the grid
//    upward from the start value; where a real multiplier of DP^n crosses −1 the flip is located
//    by bisection in the parameter, and the branch of period 2n is switched onto just beyond it
//    (from the period-n orbit displaced along the flip's eigenvector, settled by walking, then
//    polished by Newton on P^{2n}) and continued with a step shrunk with the cascade. A branch
//    ends where Newton or the step fails (a fold, or a walk that ends: its outcome is named).
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "analysis/dfc.hpp"
#include "analysis/sweep.hpp"

namespace kneewalk::analysis::bif {

struct OrbitOptions {
  int transient = 100;   // steps dropped at each value
  int record = 64;       // section states kept after them
  int max_failures = 3;  // consecutive failed values that end a direction
  dfc::Control control;  // gain 0: the uncontrolled walker
};

struct OrbitValue {
  double value = 0.0;
  sim::Outcome outcome = sim::Outcome::Walked;  // Walked: all transient + record steps walked
  int steps = 0;                                // steps walked at this value
  std::vector<Vec3> points;                     // the recorded section states
  double lyapunov = 0.0;                        // largest exponent [per step], when walked
  bool computed = false;
};

// Orbit diagram of one model over `grid` (param set per value), continued outward from the
// grid value nearest the model's own value, the walk starting from `start` there.
std::vector<OrbitValue> orbit_diagram(const BipedParams& b, const ReferenceParams& r, SweepParam param,
                                      const std::vector<double>& grid, const Vec3& start, const sim::SimOptions& so,
                                      const OrbitOptions& opt);

// Distinct points of a recorded orbit (closer than `tol` in ∞-norm are one), up to max_period;
// 0 when more (not periodic within the record).
int orbit_period(const std::vector<Vec3>& points, double tol, int max_period);

// A periodic orbit of the map by Newton on P^n from x (exact Jacobian); the orbit's n points
// and the multipliers of DP^n. nullopt when Newton or a step fails (then `failure` says which).
struct PeriodicOrbit {
  int period = 1;
  std::vector<Vec3> points;                            // x, P(x), ..., P^{n−1}(x)
  Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();  // DP^n at points[0]
  std::vector<std::complex<double>> multipliers;
  double residual = 0.0;
  bool stable() const { return !multipliers.empty() && std::abs(multipliers[0]) < 1.0; }
};
std::optional<PeriodicOrbit> find_orbit(const sim::Walker& w, const Vec3& guess, int period,
                                        sim::Outcome* failure = nullptr);

struct BranchValue {
  double value = 0.0;
  PeriodicOrbit orbit;
};
struct Flip {
  double value = 0.0;  // where the multiplier of DP^period crosses −1
  int period = 1;      // the orbit that flips (period 2·period is born)
  Vec3 point = Vec3::Zero();
};
struct Branch {
  int period = 1;
  std::vector<BranchValue> values;
  // Why it ends: "grid end", "flip", "fold (Newton failed)", "merges into period n/2", or a step outcome.
  std::string end;
  double end_value = 0.0;
  // The period-1 branch, also continued downward from the start: why it ends there (as `end`;
  // empty when it was not continued below).
  std::string below;
  double below_value = 0.0;
};
struct BranchOptions {
  int max_period = 16;     // the deepest level followed
  double flip_tol = 1e-7;  // bisection width of a flip in the parameter
  int settle_steps = 300;  // walk beyond a flip before Newton on the doubled period
};
struct Cascade {
  std::vector<Branch> branches;  // period 1, 2, 4, ...
  std::vector<Flip> flips;       // in order of the cascade
  // (f_{k} − f_{k−1}) / (f_{k+1} − f_k) over successive flips (Feigenbaum's 4.669… reference).
  std::vector<double> ratios;
};
// The cascade upward from grid[start] of one model, from the guess `start_state`; the period-1
// branch is also continued downward to grid[0] (its values then run from low to high).
Cascade follow_cascade(const BipedParams& b, const ReferenceParams& r, SweepParam param,
                       const std::vector<double>& grid, std::size_t start, const Vec3& start_state,
                       const sim::SimOptions& so, const BranchOptions& opt = {});

}  // namespace kneewalk::analysis::bif
