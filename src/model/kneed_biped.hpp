#pragma once
// The planar kneed biped with semicircular feet (Fig. 1, Appendix A), derived from the
// kinematics of its point masses. Angles are from the vertical; for every segment the unit
// vector from its lower end toward the hip is e(θ) = (sin θ, cos θ). θ1: stance leg,
// θ2: swing thigh, θ3: swing shank. Knee flexion is θ3 − θ2 ≥ 0 (the shank swings back).
#include <array>

#include <Eigen/Dense>

#include "model/params.hpp"
#include "model/pose.hpp"

namespace kneewalk {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Knee flexion reference f(t) of eq. (4) and its first two time derivatives.
struct KneeReference {
  double f = 0.0, df = 0.0, ddf = 0.0;
};
KneeReference knee_reference(const ReferenceParams& ref, double t);

// The model: parameters plus the constants derived from them once (the point-mass table).
// Immutable after construction; every function below is pure in it.
class KneedBiped {
 public:
  // Each point mass sits at base + Σ_j c_j e(θ_j), base = (x_foot + R θ1, R) being the
  // stance-foot centre. This table is the whole model: M, C, g, energy and kinematics follow.
  struct MassPoint {
    double m;
    std::array<double, 3> c;
  };

  explicit KneedBiped(const BipedParams& p);  // validates; throws ParameterError
  const BipedParams& params() const { return p_; }
  const std::array<MassPoint, 4>& mass_points() const { return masses_; }
  double stance_inertia() const { return I_; }

 private:
  BipedParams p_;
  std::array<MassPoint, 4> masses_;
  double I_;
};

// M(θ), the velocity-product vector h = C(θ, θ̇) θ̇, and the gravity vector g(θ) of eq. (1).
struct Dynamics {
  Mat3 M;
  Vec3 h;
  Vec3 g;
};
Dynamics dynamics(const KneedBiped& model, const Vec3& th, const Vec3& dth);

// The Coriolis/centrifugal matrix itself, C = Σ m J^T dJ/dt (so dM/dt − 2C is skew).
Mat3 coriolis_matrix(const KneedBiped& model, const Vec3& th, const Vec3& dth);

// Where everything is. x_foot is the stance-foot centre's x when θ1 = 0 (it rolls: x = x_foot + R θ1).
struct Kinematics {
  Vec2 stance_foot;   // centre of the stance foot
  Vec2 stance_com;    // m1
  Vec2 stance_knee;
  Vec2 hip;           // mH
  Vec2 thigh_mass;    // m2
  Vec2 knee;          // swing knee
  Vec2 shank_mass;    // m3
  Vec2 swing_foot;    // centre of the swing foot
};
Kinematics kinematics(const KneedBiped& model, const Vec3& th, double x_foot = 0.0);

// Height of the lowest point of the swing foot's arc above the ground.
double clearance(const KneedBiped& model, const Vec3& th);
// Rate of change of clearance.
double clearance_rate(const KneedBiped& model, const Vec3& th, const Vec3& dth);
// Horizontal offset of the swing-foot centre ahead of the stance-foot centre.
double swing_foot_lead(const KneedBiped& model, const Vec3& th);
// Distance between the hip and the centre of mass of the swing leg (Fig. 10(f)).
double hip_to_swing_com(const KneedBiped& model, const Vec3& th);

double kinetic_energy(const KneedBiped& model, const Vec3& th, const Vec3& dth);
double potential_energy(const KneedBiped& model, const Vec3& th);
inline double total_energy(const KneedBiped& model, const Vec3& th, const Vec3& dth) {
  return kinetic_energy(model, th, dth) + potential_energy(model, th);
}

// The knee is actuated so that θ3 − θ2 = f(t) exactly (eqs. 5–13): the swing leg keeps two
// degrees of freedom q = (θ1, θ2). Returns the accelerations and the knee torque u_K of eq. (10).
struct ConstrainedMotion {
  double ddth1 = 0.0, ddth2 = 0.0;
  double u = 0.0;
};
ConstrainedMotion constrained_motion(const KneedBiped& model, double th1, double th2, double dth1,
                                     double dth2, const KneeReference& f);

// Full joint state from the reduced one: θ3 = θ2 + f, θ̇3 = θ̇2 + ḟ.
inline Vec3 full_angles(double th1, double th2, double f) { return {th1, th2, th2 + f}; }

// Knee-lock impact (Appendix B.1, eq. 18): completely inelastic, θ̇2 = θ̇3 afterwards.
Vec3 knee_impact(const KneedBiped& model, const Vec3& th, const Vec3& dth_minus);

// Geometric snapshot for renderers.
WalkerPose pose(const KneedBiped& model, const Vec3& th, double x_foot, double t, int step);

}  // namespace kneewalk
