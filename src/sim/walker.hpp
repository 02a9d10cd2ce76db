#pragma once
// Hybrid simulator of the kneed biped: phase I (knee flexion tracking eq. 4), knee lock at
// T_set, phase II (knee locked), heel strike located on the dense output, impact map and
// exchange of legs. Every step ends in a typed Outcome; nothing throws once constructed.
#include <optional>

#include "model/impact.hpp"
#include "model/kneed_biped.hpp"
#include "sim/hybrid.hpp"
#include "sim/variational.hpp"

namespace kneewalk::sim {

struct JointState {
  Vec3 th = Vec3::Zero();
  Vec3 dth = Vec3::Zero();
};

// A sample of the continuous motion, taken at exact times on the dense output.
struct Sample {
  double t = 0.0;       // global time [s]
  int step = 0;
  int phase = 1;        // 1: before T_set (knee tracking f), 2: knee locked
  JointState state;
  double x_foot = 0.0;  // stance-foot rolling reference (its centre is at x_foot + R θ1)
  double torque = 0.0;  // u_K
  double energy = 0.0;
  double clearance = 0.0;
};

using Sampler = BasicSampler<Sample>;

struct StepResult {
  Outcome outcome = Outcome::NoHeelStrike;
  double duration = 0.0;        // step period T for a walked step; time of failure otherwise
  JointState start;             // just after the previous heel strike
  JointState before_impact;     // just before this step's heel strike (or at failure)
  JointState next;              // just after this step's heel strike (walked steps)
  double x_foot_next = 0.0;
  double hip_advance = 0.0;     // step length: hip's horizontal advance over the step [m]
  double knee_work = 0.0;       // ∫ |u_K (θ̇2 − θ̇3)| dt over the step [J]
  std::optional<double> midswing_clearance;  // clearance when the swing foot passes the stance foot
  double min_clearance = 0.0;   // lowest local minimum of the swing-foot clearance (mid-swing dip)
  bool scuffed = false;         // the swing foot went below the ground somewhere mid-swing
  double knee_lock_loss = 0.0;  // kinetic energy lost at the knee lock [J]
  double impact_loss = 0.0;     // kinetic energy lost at the heel strike [J]
};

// The walker's inputs as a user states them (command line, Python): the robot, the reference and
// whether a scuffing step ends walking.
struct WalkerInputs {
  BipedParams params;
  ReferenceParams ref;
  Scuffing scuffing = Scuffing::EndsStep;
  SimOptions sim() const {
    SimOptions o;
    o.scuffing = scuffing;
    return o;
  }
};

class Walker {
 public:
  // Throws ParameterError for impossible parameters.
  Walker(const BipedParams& p, const ReferenceParams& ref, const SimOptions& opt = {});

  // One step from `start` (θ3 − θ2 = f(0) and θ̇3 − θ̇2 = ḟ(0) are implied: the knee tracks f).
  // t0 is the global time of the step start, used for sampling.
  StepResult step(const JointState& start, double x_foot = 0.0, double t0 = 0.0,
                  Sampler* sampler = nullptr) const;

  // The same step from the section state s, with its exact derivatives with respect to s and,
  // when `parameters`, to (A_m, T_set, δ) (sim/variational.hpp); `sens` is filled when the step
  // was walked. The variational equations share the stepper's error control, so the step's
  // values agree with step()'s to the integration tolerance, not to the last bit.
  StepResult step_with_sensitivity(const Vec3& s, bool parameters, StepSensitivity& sens) const;

  const KneedBiped& model() const { return model_; }
  const BipedParams& params() const { return model_.params(); }
  const ReferenceParams& reference() const { return ref_; }
  const SimOptions& options() const { return opt_; }

 private:
  template <int K>
  StepResult run_step(const JointState& start, double x_foot, double t0, Sampler* sampler,
                      StepSensitivity* sens) const;

  KneedBiped model_;
  ReferenceParams ref_;
  SimOptions opt_;
};

using WalkResult = BasicWalk<StepResult>;
// Walks up to n steps; stops at the first step that fails.
WalkResult walk(const Walker& w, const JointState& start, int n, Sampler* sampler = nullptr);

// The post-impact state on the Poincaré section (θ1, θ̇1, θ̇2): θ2 = θ3 = −θ1, θ̇3 = θ̇2.
JointState from_section(const Vec3& s);
Vec3 to_section(const JointState& j);

}  // namespace kneewalk::sim
