#pragma once
// Physical and reference-trajectory parameters of the kneed biped (Table I, eq. 4).
// Plain data: the stance leg's m1, r1, I are derived from the swing-leg segments so that
// changing a segment keeps the two legs the same body.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace kneewalk {

class KneeTable;  // model/knee_table.hpp

// Thrown when a parameter set is physically impossible; what() names the culprit.
struct ParameterError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct BipedParams {
  double m2 = 1.0;   // thigh mass [kg]
  double m3 = 4.0;   // shank mass [kg]
  double mH = 5.5;   // hip mass [kg]
  double a2 = 0.40;  // thigh length [m]
  double a3 = 0.60;  // shank length [m]
  double r2 = 0.20;  // hip to thigh mass [m]
  double r3 = 0.30;  // knee to shank mass [m]
  double l = 1.00;   // leg length, a2 + a3 [m]
  double R = 0.50;   // foot radius; foot centre at R from the sole end [m]
  double g = 9.81;   // gravity [m/s^2]
  // Ground slope γ [rad], downhill toward +x: gravity is rotated by γ in the ground's frame, in
  // which every angle is measured. Not a Table I field (0 on the paper's level ground), so that
  // the recorded parameters of level runs keep their bytes; to_json records it when non-zero.
  double slope = 0.0;

  // Section 6.1 changes "a2, a3, r2, r3" only. Unset (the consistent reading), the stance leg's
  // m1, r1, I follow the segments; set, single support keeps these values (Table I's) while the
  // segments change. The heel-strike map (Appendix B) always uses the segments.
  struct StanceLeg {
    double m1, r1, I;
  };
  std::optional<StanceLeg> stance_kept;

  // Stance leg as one rigid body (knee locked): mass, COM distance from the sole end, inertia.
  double m1() const { return stance_kept ? stance_kept->m1 : m2 + m3; }
  double r1() const { return stance_kept ? stance_kept->r1 : segments_r1(); }
  double I() const;
  double segments_r1() const { return (m2 * (a3 + a2 - r2) + m3 * (a3 - r3)) / (m2 + m3); }
  double total_mass() const { return 2.0 * m1() + mH; }  // M_g of eq. (14)

  // Throws ParameterError naming the first offending parameter.
  void validate() const;
};

// Reference trajectory of the knee flexion, eq. (4): bending starts at delta, ends at T_set.
struct ReferenceParams {
  double Am = 1.2;     // amplitude [rad]
  double Tset = 0.8;   // settling time [s]
  double delta = 0.2;  // bending delay [s]; 0 gives eq. (3)
  // Empty: eq. (4). Otherwise the knee follows the Bézier flexion of these ordinates [rad] on
  // [0, T_set] instead (bezier_reference_t); Am is then unused and δ must be 0.
  std::vector<double> shape{};
  // Set: the knee follows this sampled flexion instead (model/knee_table.hpp); T_set must be its
  // period, Am is unused, δ must be 0 and shape empty. Shared: the table is immutable.
  std::shared_ptr<const KneeTable> table{};
  void validate() const;
};

// The Section 6.1 family: thigh length a2 with a2 + a3 = l, masses at the segment middles.
BipedParams with_thigh_length(BipedParams p, double a2);

}  // namespace kneewalk
