#pragma once
// Hybrid simulator of the telescopic-leg biped (Fig. 3), on the same machinery as the kneed
// walker (sim/hybrid.hpp): piecewise integration with events on the dense output, typed
// sim::Outcome, fixed-rate sampling and the walk loop.
// One step: swing-leg mass pumped by eq. (2) until T_set, then the leg is straight; heel strike
// at the swing foot's touchdown ahead; impact and exchange of legs.
#include <array>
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
  LegReference b;          // b2 and its rates
  double x_foot = 0.0;     // stance foot
  double force = 0.0;      // actuator force u along the swing leg [N]
  double energy = 0.0;     // total mechanical energy [J]
  double clearance = 0.0;  // swing-foot height [m]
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
  double impact_loss = 0.0;    // kinetic energy lost at this step's strike [J]
  double min_clearance = 0.0;  // lowest swing-foot height between lift-off and touchdown [m]
};

// The telescopic walker's step as a hybrid system (sim/hybrid.hpp). State (θ1, θ2, θ̇1, θ̇2,
// ∫u ḃ2 dt, ∫u ḃ2 dt while ḃ2 < 0): b2 is prescribed, so the state is the legs' alone. Two phases
// (pumping up to T_set, then the leg straight), no interior reset; the heel strike when walked.
class TelescopicSystem {
 public:
  using State = std::array<double, 6>;
  using Start = TelescopicState;
  using Sample = TelescopicSample;
  struct Record {
    TelescopicStep step;
  };
  enum Witness { kTouchdown, kTurnBack, kFall, kDip };
  static constexpr std::array<WitnessSpec, 4> witness_specs{{
      {"touchdown", Crossing::Down},  // swing-foot height above the ground
      {"turn-back", Crossing::Down},  // θ̇1: the stance leg stops
      {"fall", Crossing::Down},       // π/2 − |θ1|: the stance leg reaches horizontal
      {"dip", Crossing::Up},          // swing-foot vertical velocity: a local minimum of its height
  }};

  TelescopicSystem(const TelescopicParams& p, const TelescopicReference& ref, const SimOptions& opt)
      : p_(p), ref_(ref), opt_(opt) {}

  // HybridSystem
  void flow(const State& y, State& dy, double t) const;
  std::array<double, witness_specs.size()> witnesses(double t, const State& y) const;
  bool on_event(int which, double t, const State& y, Record& rec) const;
  std::array<double, 2> breaks() const;  // T_set (the kink of b̈2), the time limit
  void at_break(double, State&, Record&) const {}
  const Tolerances& tolerances() const { return opt_.tol; }

  // WalkingSystem
  Record open(const TelescopicState& start) const;
  bool refuse(const TelescopicState& start, Record& rec) const;
  State initial_state(const TelescopicState& start) const;
  Sample sample(double t, const State& y, double x_foot) const;
  void close(const TelescopicState& start, double x_foot, const SegmentEnd<State>& end, Record& rec) const;
  void land(double x_foot, const SegmentEnd<State>& end, Record& rec) const;

  // The heel-strike reset, callable alone (model/telescopic_biped.hpp): legs exchanged.
  TelescopicHeelStrike heel_strike(const TelescopicState& before, double x_foot) const;
  // The swing foot's vertical velocity (the dip witness) at step time t.
  double clearance_rate(double t, const State& y) const;

 private:
  const TelescopicParams& p_;
  const TelescopicReference& ref_;
  const SimOptions& opt_;
};

class TelescopicWalker {
 public:
  TelescopicWalker(const TelescopicParams& p, const TelescopicReference& ref, const SimOptions& opt = {});
  TelescopicStep step(const TelescopicState& start, double x_foot = 0.0, double t0 = 0.0,
                      TelescopicSampler* sampler = nullptr) const;
  const TelescopicParams& params() const { return p_; }
  const TelescopicReference& reference() const { return ref_; }
  const SimOptions& options() const { return opt_; }
  // The step as a hybrid system (a view of this walker): its witnesses and reset map.
  TelescopicSystem system() const { return {p_, ref_, opt_}; }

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

// The step map on the section: nullopt unless walked (its fixed point: analysis/telescopic_gait.hpp).
std::optional<Eigen::Vector3d> telescopic_map(const TelescopicWalker& w, const Eigen::Vector3d& s);

}  // namespace kneewalk::sim
