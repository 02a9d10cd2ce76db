#pragma once
// Rough ground: the step-to-step map with the ground height as an input, its
// linearisation, the gait sensitivity norm (Hobbelen and Wisse 2007) and the mean first-passage
// time on i.i.d. normal terrain (Byl and Tedrake 2009), by Monte Carlo and by a Markov chain.
//
// After a heel strike onto a level h above the old one, the knees are straight but θ1 + θ2 ≠ 0,
// so the post-impact state is four-dimensional: x = (θ1, θ2, θ̇1, θ̇2) (θ3 = θ2, θ̇3 = θ̇2). On
// level ground it stays on the paper's three-dimensional section θ2 = −θ1. The map is
// x_{k+1} = P(x_k, h_k), h_k the height of step k's landing above its stance level.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "analysis/basin.hpp"
#include "sim/walker.hpp"

namespace kneewalk::analysis {

using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

Vec4 post_impact_state(const sim::JointState& j);  // (θ1, θ2, θ̇1, θ̇2)
sim::JointState joint_from_post_impact(const Vec4& x);
Vec4 section_to_post_impact(const Vec3& s);  // θ2 = −θ1

// The gait indicators of Hobbelen and Wisse, per step: period, step length (hip advance), speed.
inline constexpr int kIndicators = 3;
using Indicators = Eigen::Vector3d;
Indicators indicators(const sim::StepResult& s);

// One step of P from x onto a landing at height h above the stance level; the ground behind
// the stance foot (where the swing foot starts) is at `behind` (−h_{k−1}).
struct TerrainStep {
  sim::StepResult step;
  std::optional<Vec4> next;  // when walked
};
TerrainStep terrain_map(const sim::Walker& w, const Vec4& x, double h, double behind);
// The same integrated with `opt` instead of the walker's own options (sim::Walker::step).
TerrainStep terrain_map(const sim::Walker& w, const sim::SimOptions& opt, const Vec4& x, double h, double behind);

// Disturbance channels: the ground height h_k [m] and a horizontal hip-velocity kick v_k [m/s]
// applied just after the heel strike (θ̇1 changes by v/(R + (l − R) cos θ1), the swing leg's
// angular velocity is kept), so that the two enter as x_k ↦ x_k + E v_k.
inline constexpr int kChannels = 2;

// The linearised map about the level gait x*: x_{k+1} − x* = A (x_k − x*) + B d_k, and the
// indicators y_k − y* = C (x_k − x*) + D d_k, d = (h, v). By central differences of the
// simulator (step `eps`, tolerances 1e-12): the section part of A agrees with the exact
// sensitivities of sim::Walker::step_with_sensitivity (a test).
struct TerrainLinearisation {
  Vec4 x_star = Vec4::Zero();
  Indicators y_star = Indicators::Zero();
  Mat4 A = Mat4::Zero();
  Eigen::Matrix<double, 4, kChannels> B = Eigen::Matrix<double, 4, kChannels>::Zero();
  Eigen::Matrix<double, kIndicators, 4> C = Eigen::Matrix<double, kIndicators, 4>::Zero();
  Eigen::Matrix<double, kIndicators, kChannels> D = Eigen::Matrix<double, kIndicators, kChannels>::Zero();
};
// nullopt when a perturbed step fails (the gait is at the edge of walking).
std::optional<TerrainLinearisation> linearise_terrain_map(const sim::Walker& w, const Vec3& fixed_point,
                                                          double eps = 1e-6);

// The H2 gain of each channel to each indicator: the stationary standard deviation of the
// indicator per unit standard deviation of white noise in that channel alone, sqrt(Y_ii) with
// Y = C X Cᵀ + D Dᵀ, X = A X Aᵀ + B Bᵀ; the gait sensitivity norm of a channel is
// sqrt(Σ_i Y_ii) (indicators in s, m, m/s).
struct GaitSensitivityNorm {
  Eigen::Matrix<double, kIndicators, kChannels> gain = Eigen::Matrix<double, kIndicators, kChannels>::Zero();
  Eigen::Matrix<double, 1, kChannels> norm = Eigen::Matrix<double, 1, kChannels>::Zero();
};
GaitSensitivityNorm gait_sensitivity_norm(const TerrainLinearisation& lin);
// The stationary covariance X of the state deviation under unit white noise in channel c.
Mat4 stationary_state_covariance(const TerrainLinearisation& lin, int channel);

// Terrain heights h_k ~ N(0, σ²), reproducible: walk `walk` of a run with `seed` draws from its
// own generator, so that any split of the walks over threads or shards gives the same heights.
std::vector<double> terrain_heights(std::uint64_t seed, std::uint64_t walk, int steps, double sigma);

// A walk over the given heights from post-impact state x0 on level ground (behind = 0), the
// nonlinear simulation; and the same heights through the linearisation from x*.
struct TerrainWalk {
  std::vector<Indicators> y;  // one per walked step
  sim::Outcome outcome = sim::Outcome::Walked;
};
TerrainWalk indicator_walk(const sim::Walker& w, const Vec4& x0, const std::vector<double>& heights);
std::vector<Indicators> walk_linearised(const TerrainLinearisation& lin, const std::vector<double>& heights);
// Sample variance of each indicator over the series.
Indicators sample_variance(const std::vector<Indicators>& y);

// Steps walked before the first failure, up to `cap` (a capped walk is censored).
struct FirstPassage {
  int steps = 0;
  bool fell = false;
};
FirstPassage first_passage(const sim::Walker& w, const Vec4& x0, std::uint64_t seed, std::uint64_t walk, double sigma,
                           int cap);

// The MFPT from walks that start at the gait: the failure rate's maximum-likelihood estimate
// with censoring, MFPT = (steps walked in all) / falls, and its 95 % interval from the Poisson
// count of falls (normal approximation, falls ≥ 10; with no fall only a lower bound).
struct MfptEstimate {
  std::size_t walks = 0, falls = 0, capped = 0;
  double steps = 0.0;                     // steps walked in all
  double mfpt = 0.0, lo = 0.0, hi = 0.0;  // hi = +inf with fewer than 10 falls
};
MfptEstimate estimate_mfpt(const std::vector<FirstPassage>& walks);

// Markov chain over a mesh of the post-impact section (Byl and Tedrake): a grid of `res` points
// per axis along the `dims` leading principal axes of the linearised stationary covariance at σ
// (± `span` standard deviations; the other principal coordinates at their mean). The level
// gait has two slow multipliers (0.89, 0.86 at the nominal gait) and the fast response to the
// last height, so the walk lives near a three-dimensional set: dims = 3 (a fourth axis moves
// the result by ~2 %). From each node, the heights that still walk form an interval found by
// bisection: the failure probability beyond it is exact from the normal CDF, and a `nodes`-point
// Gauss–Legendre rule in the probability Φ(h/σ) over the interval carries the transitions (from
// a node whose level step fails, the rule spans ± 8σ and each height's own outcome decides: a
// step down or up may still walk from there), each
// landing state shared among the corners of its mesh cell by multilinear weights. λ2 is the
// largest eigenvalue of the chain's transient part (power iteration): the largest one of the
// full chain is the absorbing failure state's 1. MFPT ≈ 1/(1 − λ2).
struct MarkovOptions {
  int res = 11;
  int dims = 3;
  double span = 3.0;
  int nodes = 8;
  int threads = 0;
};
struct MarkovResult {
  std::size_t states = 0;
  double lambda2 = 0.0;
  double mfpt = 0.0;            // 1/(1 − λ2): from the quasi-stationary distribution
  double mfpt_from_gait = 0.0;  // expected attempted steps to failure from the gait (the mesh's centre), (I − Q) t = 1
  double fall_share = 0.0;      // share of the mesh's transitions (weighted) that fail
};
MarkovResult markov_mfpt(const sim::Walker& w, const TerrainLinearisation& lin, double sigma, const MarkovOptions& opt);

}  // namespace kneewalk::analysis
