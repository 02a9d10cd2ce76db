#pragma once
// Hybrid simulator of the telescopic-leg biped (Fig. 3), on the same machinery as the kneed
// walker (sim/hybrid.hpp): piecewise integration with events on the dense output, typed
// sim::Outcome, fixed-rate sampling and the walk loop.
// One step: swing-leg mass pumped by eq. (2) until T_set, then the leg is straight; heel strike
// at the swing foot's touchdown ahead; impact and exchange of legs.
#include <optional>

#include "model/telescopic_biped.hpp"
#include "sim/hybrid.hpp"

namespace kneewalk::sim {

struct TelescopicState {
  Vec2d th = Vec2d::Zero();
  Vec2d dth = Vec2d::Zero();
};

struct TelescopicSample {
  double t = 0.0;  // global time [s]
  int step = 0;
  TelescopicState state;
  LegReference b;         // b2 and its rates
  double x_foot = 0.0;    // stance foot
  double force = 0.0;     // actuator force u along the swing leg [N]
  double energy = 0.0;    // total mechanical energy [J]
  double clearance = 0.0; // swing-foot height [m]
};

using TelescopicSampler = BasicSampler<TelescopicSample>;

struct TelescopicStep {
  Outcome outcome = Outcome::NoHeelStrike;
  double duration = 0.0;
  TelescopicState start, before_impact, next;
  double x_foot_next = 0.0;
  double step_length = 0.0;      // hip advance [m]
  double pumping_work = 0.0;     // ∫ u ḃ2 dt over the step [J]
  double shortening_work = 0.0;  // ∫ u ḃ2 dt while ḃ2 < 0 [J]
  double energy_start = 0.0;     // total energy just after the previous strike [J]
  double energy_before_impact = 0.0;
  double impact_loss = 0.0;      // kinetic energy lost at this step's strike [J]
  double min_clearance = 0.0;    // lowest swing-foot height between lift-off and touchdown [m]
};

class TelescopicWalker {
 public:
  TelescopicWalker(const TelescopicParams& p, const TelescopicReference& ref, const SimOptions& opt = {});
  TelescopicStep step(const TelescopicState& start, double x_foot = 0.0, double t0 = 0.0,
                      TelescopicSampler* sampler = nullptr) const;
  const TelescopicParams& params() const { return p_; }
  const TelescopicReference& reference() const { return ref_; }
  const SimOptions& options() const { return opt_; }

 private:
  TelescopicParams p_;
  TelescopicReference ref_;
  SimOptions opt_;
};

using TelescopicWalk = BasicWalk<TelescopicStep>;
TelescopicWalk walk(const TelescopicWalker& w, const TelescopicState& start, int n,
                    TelescopicSampler* sampler = nullptr);

// Poincaré section just after heel strike: (θ1, θ̇1, θ̇2) with θ2 = −θ1.
TelescopicState telescopic_from_section(const Eigen::Vector3d& s);
Eigen::Vector3d telescopic_to_section(const TelescopicState& s);

// The step map on the section (nullopt unless walked) and its fixed point by Newton.
std::optional<Eigen::Vector3d> telescopic_map(const TelescopicWalker& w, const Eigen::Vector3d& s);

}  // namespace kneewalk::sim
