#pragma once
// The last steps of a basin walk, predicted instead of walked (BasinClassifier::classify).
//
// A member's walk spends most of its steps near the fixed point x*: from 2 % of x* to the 1e-4
// capture ball takes about 38 of its ~52 steps (Fig. 15's grid). There the walked map is its
// third-order Taylor model plus a quartic remainder. The model is fitted once (the exact
// Jacobian, its first and second central differences, samples of the remainder), and each
// predicted iterate carries a bound on its distance from the iterate the walk would give. The classifier
// lets a test on a predicted iterate decide only when no point within the bound could answer it
// otherwise; when one could, it walks from where the prediction began. So the classes and step
// counts are the walk's, as long as the bound holds; the bound's terms are measured at set-up
// with a factor of two to spare.
//
// Coordinates: e = (x − x*) / |x*| component-wise (the basin's relative metric); the bound is
// kept in the max-norm of z = V⁻¹ e, V the eigenvectors of the map's Jacobian A there, where A
// is diagonal and shrinks any z by its spectral radius λ.
#include <optional>

#include <Eigen/Dense>

#include "sim/walker.hpp"

namespace kneewalk::analysis {

class BasinTail {
 public:
  struct Iterate {
    Vec3 x;                // the predicted section state
    double z_bound = 0.0;  // its distance from the walked iterate, at most, in the z max-norm
  };

  // The model of w's map about `center` (a stable fixed point: the metric's centre, `scale` its
  // |x*_i|), valid within z max-norm `entry`, or within a half, a quarter or an eighth of it where
  // the remainder sampled there does not yet shrink like s⁴ with the radius s (the map is not
  // smooth enough so far out). nullopt where it cannot be built: multipliers not real and
  // distinct inside the unit circle, a sample step that is not walked, or no such radius.
  static std::optional<BasinTail> fit(const sim::Walker& w, const Vec3& center, const Vec3& scale, double entry);

  // Whether a walk at x may hand over to the model.
  bool contains(const Vec3& x) const;
  // The model's next iterate from a walked one (bound 0) or a predicted one; nullopt when the
  // prediction would leave the region where the remainder was measured.
  std::optional<Iterate> next(const Iterate& it) const;

  // The bound in the basin's relative metric.
  double metric_bound(const Iterate& it) const { return z_to_metric_ * it.z_bound; }

  double entry() const { return entry_; }
  double quartic_constant() const { return k4_; }  // remainder ≤ k4 s⁴ + noise, s the z max-norm
  double noise() const { return eta_; }

 private:
  Vec3 relative(const Vec3& x) const { return (x - center_).cwiseQuotient(scale_); }
  double z_norm(const Vec3& e) const { return (v_inv_ * e).cwiseAbs().maxCoeff(); }
  Vec3 model(const Vec3& e) const;  // the Taylor model in relative coordinates

  Vec3 center_, scale_;
  Vec3 c0_;       // P(x*) − x*, relative (the walk's own fixed point is not x*'s to the bit)
  Mat3 a_;        // ∂P in relative coordinates
  Mat3 h_[3];     // ∂A/∂e_j: the model's quadratic term is ½ Σ_j e_j h_j e
  Mat3 t_[3][3];  // ∂²A/∂e_j∂e_k: its cubic term is ⅙ Σ_jk e_j e_k t_jk e
  Mat3 v_, v_inv_;
  double lambda_ = 1.0;  // spectral radius of A: its z max-norm
  double kq_ = 0.0;      // |½ H[a, b]| ≤ kq |a| |b| in the z max-norm
  double kc_ = 0.0;      // |⅙ T[a, b, c]| ≤ kc |a| |b| |c|
  double k4_ = 0.0;
  double eta_ = 0.0;          // the walk's own noise per step, z max-norm
  double z_to_metric_ = 0.0;  // relative metric ≤ z_to_metric · z max-norm
  double entry_ = 0.0;
};

}  // namespace kneewalk::analysis
