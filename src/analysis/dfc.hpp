#pragma once
// Step-to-step delayed feedback control of the gait (Pyragas-type, as Sugimoto and Osuka applied
// it to quasi-passive walkers). The formulation, a documented choice:
//   the amplitude of step k is  A_m,k = A_m + sat(K · (x_k − x_{k−1})),
// x one component of the post-impact section state (θ1, θ̇1 or θ̇2) after heel strikes k and
// k − 1, sat a clamp to ±max_change so that the reference stays a bounded member of its family
// (T_set and δ are not touched; the step must still land after T_set). The control term vanishes
// on a period-1 orbit, so the controlled walker has the uncontrolled fixed point and only its
// stability changes. The controlled map acts on z = (s_k, s_{k−1}) ∈ R⁶:
//   z ↦ (P(s_k; A_m,k), s_k),
// and at the fixed point its Jacobian is [[P_s + K P_A cᵀ, −K P_A cᵀ], [I, 0]] with c = e_x.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/gait.hpp"
#include "geometry/interval.hpp"

namespace kneewalk::analysis::dfc {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

enum class Feedback { Th1 = 0, Dth1 = 1, Dth2 = 2 };  // the section component x fed back
std::string_view to_string(Feedback f);               // "th1", "dth1", "dth2"
std::optional<Feedback> parse_feedback(std::string_view name);

struct Control {
  double gain = 0.0;  // K [rad of A_m per unit of x]
  Feedback state = Feedback::Th1;
  double max_change = 0.3;  // |A_m,k − A_m| ≤ this [rad]
  int index() const { return static_cast<int>(state); }
};
// The control as a sidecar records it: {"gain", "state", "max_change"}.
nlohmann::json to_json(const Control& c);

// The amplitude of the step from s_k with s_{k−1} before it.
double controlled_amplitude(double Am, const Control& c, const Vec3& s, const Vec3& s_prev);

// One controlled step: the walker's reference with A_m,k. `amplitude` is what was applied.
struct ControlledStep {
  MapStep map;
  double amplitude = 0.0;
};
ControlledStep controlled_step(const sim::Walker& w, const Control& c, const Vec3& s, const Vec3& s_prev);

// Steps of a walk that samples them (simulate, video): step(start, x_foot, t, sampler, ground)
// takes the walker's step with A_m,k from the section states it starts from and the one before
// (the first step: x_{−1} = x_0, so the control starts at zero). One stepper per walk, its steps
// in order.
class ControlledStepper {
 public:
  ControlledStepper(const sim::Walker& w, const Control& c) : w_(w), c_(c) {}
  sim::StepResult step(const sim::JointState& start, double x_foot = 0.0, double t0 = 0.0,
                       sim::Sampler* sampler = nullptr, sim::Ground ground = {});
  double last_amplitude() const { return amplitude_; }

 private:
  const sim::Walker& w_;
  Control c_;
  std::optional<Vec3> prev_;  // the section state the previous step started from
  double amplitude_ = 0.0;
};

// The controlled map on z = (s_k, s_{k−1}); nullopt when the step fails.
std::optional<Vec6> controlled_map(const sim::Walker& w, const Control& c, const Vec6& z);

// The augmented Jacobian from the uncontrolled map's ∂P/∂s and ∂P/∂A_m (unsaturated control).
Mat6 augmented_jacobian(const Eigen::Matrix3d& Ps, const Vec3& PA, const Control& c);

// The controlled map with its exact Jacobian (Walker::step_with_sensitivity; the clamp, when
// active, removes the control's column). nullopt when the step fails.
std::optional<MapValue<6>> controlled_map_with_jacobian(const sim::Walker& w, const Control& c, const Vec6& z);
// The same integrated with `opt` instead of the walker's own options (sim::Walker::step).
std::optional<MapValue<6>> controlled_map_with_jacobian(const sim::Walker& w, const sim::SimOptions& opt,
                                                        const Control& c, const Vec6& z);

// The uncontrolled map's linearisation at a fixed point, from which every gain's multipliers
// follow by linear algebra alone.
struct Linearisation {
  Eigen::Matrix3d Ps = Eigen::Matrix3d::Zero();  // ∂P/∂s
  Vec3 PA = Vec3::Zero();                        // ∂P/∂A_m
};
// At the fixed point x (tight tolerance); nullopt when the step fails.
std::optional<Linearisation> linearise(const sim::Walker& w, const Vec3& x);

// Multipliers of the controlled period-1 orbit, largest modulus first, and their spectral radius.
std::vector<std::complex<double>> controlled_multipliers(const Linearisation& l, const Control& c);
double controlled_radius(const Linearisation& l, const Control& c);

// The gains in [k_lo, k_hi] that stabilise the orbit (spectral radius < 1): a scan of `samples`
// gains, each interval's ends refined by bisection to 1e-10 in K.
std::vector<Interval> stabilising_gains(const Linearisation& l, Feedback state, double k_lo, double k_hi, int samples);

// A controlled walk from (s0, s0) of up to `steps` steps (stops at the first failure); its
// section states after every heel strike (the first is s0) and the amplitudes applied.
struct ControlledWalk {
  std::vector<Vec3> states;
  std::vector<double> amplitudes;
  std::vector<sim::StepResult> steps;
  sim::Outcome outcome = sim::Outcome::Walked;
};
ControlledWalk controlled_walk(const sim::Walker& w, const Control& c, const Vec3& s0, int steps);

// The controlled period-1 gait by Newton on the augmented map from (guess, guess), exact
// Jacobian at the Newton tolerance; its fixed point has s_k = s_{k−1}.
FixedPoint<6> find_controlled_gait(const sim::Walker& w, const Control& c, const Vec3& guess,
                                   const NewtonOptions& opt = {});

}  // namespace kneewalk::analysis::dfc
