#pragma once
// The three-link planar biped with telescopic legs (Fig. 3; Asano et al., ICRA 2005), derived
// from the kinematics of its three point masses, with the same conventions as the kneed biped:
// angles from the vertical, e(θ) = (sin θ, cos θ) points from a leg's foot toward the hip.
// θ1: stance leg (rigid, mass m at b1 below the hip), θ2: swing leg, whose mass m slides along
// it at b2(t) below the hip, b2 prescribed by eq. (2). Hip mass mH, no hip torque, point feet.
// The swing leg shortens with its mass (the foot stays l − b1 below the mass), so its length is
// l − b1 + b2: shortening lifts the foot, as the paper says of telescopic legs.
#include <array>

#include <Eigen/Dense>

#include "model/params.hpp"
#include "geometry/pose.hpp"

namespace kneewalk {

// The defaults are a generic robot for the model's unit tests; the gait of Figs. 3-4 uses the
// assumed parameters of paper/telescopic.toml (b1 = 0.5 m there), read by figures::telescopic_setup.
struct TelescopicParams {
  double m = 5.0;   // leg mass (one point mass per leg) [kg]
  double mH = 5.5;  // hip mass [kg]
  double l = 1.0;   // leg length when straightened [m]
  double b1 = 0.6;  // hip to leg mass when straightened [m]
  double g = 9.81;  // [m/s^2]
  double total_mass() const { return 2.0 * m + mH; }
  void validate() const;  // throws ParameterError
};

// Eq. (2): b2d = b1 − A_m sin³(π t / T_set) for t ≤ T_set, then b1. A_m is a length here.
struct TelescopicReference {
  double Am = 0.1;    // [m]
  double Tset = 0.6;  // [s]
  void validate() const;
};
struct LegReference {
  double b = 0.0, db = 0.0, ddb = 0.0;
};
LegReference leg_reference(const TelescopicParams& p, const TelescopicReference& ref, double t);

using Vec2d = Eigen::Vector2d;
using Mat2d = Eigen::Matrix2d;

// Positions of the masses and feet; the stance foot is at (x_foot, 0).
struct TelescopicKinematics {
  Vec2 stance_foot, stance_mass, hip, swing_mass, swing_foot;
};
TelescopicKinematics telescopic_kinematics(const TelescopicParams& p, const Vec2d& th, double b2, double x_foot = 0.0);

// Velocities of the three masses (mH, stance m, swing m) for joint rates dth and ḃ2.
std::array<Vec2, 3> mass_velocities(const TelescopicParams& p, const Vec2d& th, const Vec2d& dth, double b2,
                                    double db2);

double telescopic_kinetic_energy(const TelescopicParams& p, const Vec2d& th, const Vec2d& dth, const LegReference& b);
double telescopic_potential_energy(const TelescopicParams& p, const Vec2d& th, double b2);
inline double telescopic_energy(const TelescopicParams& p, const Vec2d& th, const Vec2d& dth, const LegReference& b) {
  return telescopic_kinetic_energy(p, th, dth, b) + telescopic_potential_energy(p, th, b.b);
}

// Equations of motion with b2 prescribed: M(θ, b2) θ̈ + h(θ, θ̇, b2, ḃ2, b̈2) + g(θ, b2) = 0
// (no hip torque, no ankle torque). u is the actuator force along the swing leg (on the mass,
// positive lengthening b2): the power it delivers is u ḃ2 = dE/dt.
struct TelescopicMotion {
  Mat2d M;
  Vec2d ddth;
  double u = 0.0;
};
TelescopicMotion telescopic_motion(const TelescopicParams& p, const Vec2d& th, const Vec2d& dth, const LegReference& b);

// Height of the swing foot above the ground and its lead ahead of the stance foot.
double telescopic_clearance(const TelescopicParams& p, const Vec2d& th, double b2);
double telescopic_swing_lead(const TelescopicParams& p, const Vec2d& th, double b2);

// Heel strike in extended coordinates q = (x_H, z_H, θa, θb): both legs hang from a free hip,
// leg a the old stance leg, leg b the striking one, both masses at b1 (the swing leg is
// straight, ḃ2 = 0, by T ≥ T_set). Completely inelastic: after the strike foot b is at rest
// (two constraints), foot a leaves the ground without impulse. Then the legs are exchanged.
using Vec4d = Eigen::Matrix<double, 4, 1>;
using Mat4d = Eigen::Matrix<double, 4, 4>;
Mat4d telescopic_extended_mass_matrix(const TelescopicParams& p, const Vec4d& q);
Eigen::Matrix<double, 2, 4> telescopic_impact_jacobian(const TelescopicParams& p, const Vec4d& q);
// Angular momentum about a ground point, in extended coordinates.
double telescopic_angular_momentum(const TelescopicParams& p, const Vec4d& q, const Vec4d& dq, Vec2 about);
double telescopic_extended_kinetic_energy(const TelescopicParams& p, const Vec4d& q, const Vec4d& dq);

struct TelescopicHeelStrike {
  Vec2d th, dth;      // after the strike, legs exchanged
  double x_foot = 0;  // new stance foot
  Vec4d q, dq_minus, dq_plus;
};
TelescopicHeelStrike telescopic_heel_strike(const TelescopicParams& p, const Vec2d& th, const Vec2d& dth,
                                            double x_foot = 0.0);

WalkerPose telescopic_pose(const TelescopicParams& p, const Vec2d& th, double b2, double x_foot, double t, int step);

}  // namespace kneewalk
