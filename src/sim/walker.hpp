#pragma once
// Hybrid simulator of the kneed biped: phase I (knee flexion tracking eq. 4), knee lock at
// T_set, phase II (knee locked), heel strike located on the dense output, impact map and
// exchange of legs. Every step ends in a typed Outcome; nothing throws once constructed.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include <boost/container/small_vector.hpp>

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
  double t = 0.0;  // global time [s]
  int step = 0;
  int phase = 1;  // 1: before T_set (knee tracking f), 2: knee locked
  JointState state;
  double x_foot = 0.0;  // stance-foot rolling reference (its centre is at x_foot + R θ1)
  double torque = 0.0;  // u_K
  double energy = 0.0;
  double clearance = 0.0;
};

using Sampler = BasicSampler<Sample>;

// The ground of one step, heights relative to the stance foot's level [m]: `behind` under the
// swing foot until it passes the stance foot (where it starts: −h of the previous step),
// `ahead` where it lands (h of this step). The edge between the two levels lies where the swing
// foot passes the stance foot; a swing foot that meets it below a step up hits the riser and
// scuffs. Level ground is {0, 0}.
struct Ground {
  double behind = 0.0;
  double ahead = 0.0;
};

struct StepResult {
  Outcome outcome = Outcome::NoHeelStrike;
  double duration = 0.0;     // step period T for a walked step; time of failure otherwise
  JointState start;          // just after the previous heel strike
  JointState before_impact;  // just before this step's heel strike (or at failure)
  JointState next;           // just after this step's heel strike (walked steps)
  double x_foot_next = 0.0;
  double hip_advance = 0.0;                  // step length: hip's horizontal advance over the step [m]
  double knee_work = 0.0;                    // ∫ |u_K (θ̇2 − θ̇3)| dt over the step [J]
  std::optional<double> midswing_clearance;  // clearance when the swing foot passes the stance foot
  double min_clearance = 0.0;                // lowest local minimum of the swing-foot clearance (mid-swing dip)
  bool scuffed = false;                      // the swing foot went below the ground somewhere mid-swing
  double knee_lock_loss = 0.0;               // kinetic energy lost at the knee lock [J]
  double impact_loss = 0.0;                  // kinetic energy lost at the heel strike [J]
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

// The kneed walker's step as a hybrid system (sim/hybrid.hpp). Its state is reduced,
// (θ1, θ2, θ̇1, θ̇2, W): θ3 = θ2 + f(t) follows the reference and W accumulates the knee work
// |u_K ḟ|; with K > 0 the state carries its sensitivity Φ (5 × K) after it, column after column
// (sim/variational.hpp), and land() fills the StepSensitivity it was given.
// A step: phase I (knee tracking f) in pieces ending at the kinks of f‴ at δ and T_set, the knee
// lock at T_set, phase II (knee locked) until a terminal witness; the heel strike when walked.
template <int K = 0>
class KneedSystem {
 public:
  static constexpr int kRows = 5;
  using State = std::array<double, kRows*(1 + K)>;
  using Start = JointState;
  using Sample = sim::Sample;
  struct Record {
    StepResult step;
    Eigen::RowVectorXd d_midswing, d_min;  // sensitivities of the two clearances (K > 0)
  };
  enum Witness { kTouchdown, kPassing, kTurnBack, kFall, kDip, kSlowest };
  // kDip and kSlowest are sentinels: a scuff or a turn-back that begins and ends within one
  // integrator step is found at its minimum (integrate_segment).
  static constexpr std::array<WitnessSpec, 6> witness_specs{{
      {"touchdown", Crossing::Down},  // swing-foot clearance above the ground
      {"passing", Crossing::Up},      // swing foot's lead ahead of the stance foot
      {"turn-back", Crossing::Down},  // θ̇1: the stance leg stops
      {"fall", Crossing::Down},       // π/2 − |θ1|: the stance leg reaches horizontal
      {"dip", Crossing::Up},          // clearance rate: a local minimum of the swing-foot height
      {"slowest", Crossing::Up},      // θ̈1: a local minimum of θ̇1
  }};

  KneedSystem(const KneedBiped& model, const ReferenceParams& ref, const SimOptions& opt,
              StepSensitivity* sens = nullptr, Ground ground = {})
      : model_(model), ref_(ref), opt_(opt), sens_(sens), ground_(ground) {}

  // HybridSystem
  void flow(const State& y, State& dy, double t) const;
  // The split flow (K = 0; sim/dop853.hpp). The time part is the reference f(t), for all of a
  // step's stage times at once (two phases per sincos2), off the stages' critical path. Within a
  // stepper step the angles move little: a stage's sines and cosines follow from those at the
  // step's start, its anchor, by trig_near, with a shorter wait than a full evaluation (the
  // stages wait on one another, so latency is the step's cost). anchor_flow evaluates in full,
  // equal to flow(y, dy, t) to the bit, and leaves the anchor at (y, t).
  using TimePart = KneeReference;
  struct Anchor {
    double th[3];
    AngleTrig tr;
  };
  void time_parts(const double* t, TimePart* out, std::size_t n) const requires(K == 0);
  void flow(const State& y, State& dy, double t, const TimePart& part, const Anchor& from) const requires(K == 0);
  void anchor_flow(const State& y, State& dy, double t, const TimePart& part, Anchor& at) const requires(K == 0);
  std::array<double, witness_specs.size()> witnesses(double t, const State& y) const;
  // Witness `which` alone, equal to witnesses(t, y)[which] to the bit: the event integrator's
  // root searches call it, so that locating the touchdown costs no dynamics evaluation.
  double witness(std::size_t which, double t, const State& y) const;
  bool on_event(int which, double t, const State& y, Record& rec) const;
  // δ, T_set and the time limit; with a sampled flexion also its sample times, so that no
  // stepper step straddles a jump of the spline's third derivative. Inline storage for the
  // three: a step of eq. (4) or a Bézier flexion allocates nothing.
  boost::container::small_vector<double, 3> breaks() const;
  void at_break(double t, State& y, Record& rec) const;  // the knee lock at T_set
  const Tolerances& tolerances() const { return opt_.tol; }

  // WalkingSystem
  Record open(const JointState& start) const;
  bool refuse(const JointState& start, Record& rec) const;
  State initial_state(const JointState& start) const;  // θ3, θ̇3 implied by the reference at 0
  Sample sample(double t, const State& y, double x_foot) const;
  void close(const JointState& start, double x_foot, const SegmentEnd<State>& end, Record& rec) const;
  void land(double x_foot, const SegmentEnd<State>& end, Record& rec) const;

  // The reset maps, each callable alone. Knee lock, eq. (18): the joint velocities just after
  // the knee locks (θ̇2 = θ̇3). Heel strike, Appendix B.2: completely inelastic, legs exchanged.
  Vec3 knee_lock(const JointState& before) const;
  HeelStrike heel_strike(const JointState& before, double x_foot) const;
  // The full joint state at step time t of a reduced state.
  JointState joint_state(double t, const State& y) const;
  // The touchdown witness: the swing foot's height above the ground under it.
  double touchdown(const Vec3& th) const;
  double touchdown(const AngleTrig& tr) const;  // the same from the angles' sines and cosines

 private:
  const KneedBiped& model_;
  const ReferenceParams& ref_;
  const SimOptions& opt_;
  StepSensitivity* sens_;
  Ground ground_;
};
extern template class KneedSystem<0>;
extern template class KneedSystem<kSectionColumns>;
extern template class KneedSystem<kSectionColumns + kParamColumns>;

class Walker {
 public:
  // Throws ParameterError for impossible parameters.
  Walker(const BipedParams& p, const ReferenceParams& ref, const SimOptions& opt = {});

  // One step from `start` (θ3 − θ2 = f(0) and θ̇3 − θ̇2 = ḟ(0) are implied: the knee tracks f).
  // t0 is the global time of the step start, used for sampling; `ground` the step's terrain.
  StepResult step(const JointState& start, double x_foot = 0.0, double t0 = 0.0, Sampler* sampler = nullptr,
                  Ground ground = {}) const;
  // The same step integrated with `opt` instead of the walker's own options (tolerances, the
  // knee work measured or not): an analysis that needs tighter maps than walking asks at the call.
  StepResult step(const SimOptions& opt, const JointState& start, double x_foot = 0.0, double t0 = 0.0,
                  Sampler* sampler = nullptr, Ground ground = {}) const;

  // The same step from the section state s, with its exact derivatives with respect to s and,
  // when `parameters`, to (A_m, T_set, δ) (sim/variational.hpp); `sens` is filled when the step
  // was walked. The variational equations share the stepper's error control, so the step's
  // values agree with step()'s to the integration tolerance, not to the last bit.
  StepResult step_with_sensitivity(const Vec3& s, bool parameters, StepSensitivity& sens) const;
  // The same integrated with `opt` instead of the walker's own options, as step(opt, ...).
  StepResult step_with_sensitivity(const SimOptions& opt, const Vec3& s, bool parameters, StepSensitivity& sens) const;

  const KneedBiped& model() const { return model_; }
  const BipedParams& params() const { return model_.params(); }
  const ReferenceParams& reference() const { return ref_; }
  const SimOptions& options() const { return opt_; }
  // The step as a hybrid system (a view of this walker): its witnesses and reset maps.
  KneedSystem<> system(Ground ground = {}) const { return {model_, ref_, opt_, nullptr, ground}; }

 private:
  KneedBiped model_;
  ReferenceParams ref_;
  SimOptions opt_;
};

using WalkResult = BasicWalk<StepResult>;
// Walks up to n steps; stops at the first step that fails.
WalkResult walk(const Walker& w, const JointState& start, int n, Sampler* sampler = nullptr);
// Walks over steps of heights h[k] (step k lands h[k] above its stance level), one step per
// height, from level ground; stops at the first step that fails.
WalkResult walk_terrain(const Walker& w, const JointState& start, std::span<const double> heights,
                        Sampler* sampler = nullptr);
// Step i's ground on that terrain: it leaves the level h[i−1] below its stance and lands h[i] above.
Ground terrain_ground(std::span<const double> heights, int i);

// The post-impact state on the Poincaré section (θ1, θ̇1, θ̇2): θ2 = θ3 = −θ1, θ̇3 = θ̇2.
JointState from_section(const Vec3& s);
Vec3 to_section(const JointState& j);

}  // namespace kneewalk::sim
