#pragma once
// Section 4's double pendulum (Fig. 5, left): the kneed biped's swing leg hanging from a fixed
// pivot, i.e. the biped's equations with the stance leg frozen upright (θ1 ≡ 0). The knee flexion
// θ3 − θ2 = f(t) is prescribed (eq. 3), leaving one degree of freedom θ2.
#include "model/kneed_biped.hpp"

namespace kneewalk {

struct PendulumMotion {
  double ddth2 = 0.0;
  double u = 0.0;  // knee torque enforcing the flexion
};
PendulumMotion pendulum_motion(const KneedBiped& model, double th2, double dth2, const KneeReference& f);

// Kinetic plus potential energy, the potential measured from the pivot.
double pendulum_energy(const KneedBiped& model, double th2, double dth2, const KneeReference& f);
// Distance from the pivot to the pendulum's centre of mass (Fig. 8).
double pendulum_pivot_to_com(const KneedBiped& model, double th2, const KneeReference& f);

// Half-period of small swings of the straight swing leg about a fixed hip: Fig. 9's optimal
// (Lavrovskii–Formalskii) pumping shortens the pendulum at the bottom of the swing (t = T/4 of
// the full period) and lengthens it at the extreme (T/2), both instantaneously.
double swing_half_period(const BipedParams& p);

}  // namespace kneewalk
