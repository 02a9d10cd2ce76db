// Rough ground: the linearised map with the ground height as an input against the
// exact section sensitivities and against nonlinear walks on random ground; the terrain's
// reproducibility; Monte Carlo and Markov-chain mean first-passage times against each other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "analysis/gait.hpp"
#include "analysis/terrain.hpp"

using namespace kneewalk;
using namespace kneewalk::analysis;

namespace {

const GaitFixedPoint& nominal() {
  static const GaitFixedPoint g = find_gait(sim::Walker(BipedParams{}, ReferenceParams{}), paper_fixed_point());
  return g;
}
const TerrainLinearisation& nominal_lin() {
  static const TerrainLinearisation l =
      *linearise_terrain_map(sim::Walker(BipedParams{}, ReferenceParams{}), nominal().fp.x);
  return l;
}

}  // namespace

TEST(TerrainMap, LevelGroundIsTheSectionMapAndItsDifferencesMatchTheExactJacobian) {
  ASSERT_TRUE(nominal().fp.converged);
  const TerrainLinearisation& lin = nominal_lin();
  sim::SimOptions o;
  o.tol.abs = o.tol.rel = kNewtonTolerance;
  o.measure_work = false;
  const MapSensitivity m =
      poincare_map_with_sensitivity(sim::Walker(BipedParams{}, ReferenceParams{}, o), nominal().fp.x, false);
  ASSERT_TRUE(m.map.next);
  // ∂x/∂s on the section: (θ1, θ2, θ̇1, θ̇2) = (s0, −s0, s1, s2).
  Eigen::Matrix<double, 4, 3> T = Eigen::Matrix<double, 4, 3>::Zero();
  T(0, 0) = 1;
  T(1, 0) = -1;
  T(2, 1) = 1;
  T(3, 2) = 1;
  const Eigen::Matrix<double, 4, 3> fd = lin.A * T;
  double worst = 0.0;
  const int rows[3] = {0, 2, 3};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(fd(rows[i], j) - m.d.next(i, j)));
  EXPECT_LT(worst, 1e-5);
  // Level ground keeps the image on the section: θ2 row = −θ1 row.
  EXPECT_LT((fd.row(1) + fd.row(0)).norm(), 1e-5);
  // The step period's differences against the exact ∂T.
  EXPECT_LT((lin.C.row(0) * T - m.d.duration).norm(), 1e-5);
  // A step up lands earlier and leaves the section (θ1 + θ2 ≠ 0).
  EXPECT_LT(lin.D(0, 0), 0.0);
  EXPECT_GT(std::abs(lin.B(0, 0) + lin.B(1, 0)), 1e-2);
  // The multipliers: the section's three, and a zero (the image of P for a given h is 3-D).
  const Eigen::VectorXcd ev = lin.A.eigenvalues();
  double smallest = 1e9;
  for (int i = 0; i < 4; ++i) smallest = std::min(smallest, std::abs(ev[i]));
  EXPECT_LT(smallest, 1e-4);
}

TEST(TerrainMap, HeightsAreReproducibleAndNormal) {
  const auto a = terrain_heights(7, 3, 20000, 1e-3);
  EXPECT_EQ(a, terrain_heights(7, 3, 20000, 1e-3));
  EXPECT_NE(a, terrain_heights(7, 4, 20000, 1e-3));
  double m = 0, v = 0;
  for (double x : a) m += x;
  m /= a.size();
  for (double x : a) v += (x - m) * (x - m);
  v /= a.size() - 1;
  EXPECT_LT(std::abs(m), 4 * 1e-3 / std::sqrt(20000.0));
  EXPECT_NEAR(std::sqrt(v), 1e-3, 0.02e-3);
}

// The same random ground through the nonlinear walker and through its linearisation: their
// indicator variances agree within 5 % (common random numbers, so the sampling noise cancels).
TEST(TerrainMap, LinearisedVarianceMatchesRandomWalkWithinFivePercent) {
  const sim::Walker w(BipedParams{}, ReferenceParams{});
  const TerrainLinearisation& lin = nominal_lin();
  const auto h = terrain_heights(1, 0, 400, 2e-4);  // σ = 0.2 mm: the touchdown is grazing, so larger σ is not linear
  const TerrainWalk walk = indicator_walk(w, lin.x_star, h);
  ASSERT_EQ(walk.outcome, sim::Outcome::Walked);
  const Indicators vs = sample_variance(walk.y), vl = sample_variance(walk_linearised(lin, h));
  for (int i = 0; i < kIndicators; ++i) EXPECT_NEAR(vs[i] / vl[i], 1.0, 0.05) << i;
}

// The H2 prediction is the stationary variance of the linearised walk: 1e6 linear steps (cheap;
// the nonlinear walks' 1e5-step check against it, within 5 %, is the gsn extra's claim
// gsn-prediction-equals-simulated) give σ² Y_ii within 2 % (sampling error ≈ 0.4 %).
TEST(TerrainMap, LinearisedWalkVarianceIsTheH2Prediction) {
  const TerrainLinearisation& lin = nominal_lin();
  const GaitSensitivityNorm g = gait_sensitivity_norm(lin);
  const double sigma = 2e-4;
  const Indicators v = sample_variance(walk_linearised(lin, terrain_heights(1, 0, 1000000, sigma)));
  for (int i = 0; i < kIndicators; ++i)
    EXPECT_NEAR(v[i] / (sigma * sigma * g.gain(i, 0) * g.gain(i, 0)), 1.0, 0.02) << i;
}

TEST(TerrainMap, GaitSensitivityNormIsTheStationaryGain) {
  const TerrainLinearisation& lin = nominal_lin();
  const GaitSensitivityNorm g = gait_sensitivity_norm(lin);
  // Against the impulse response summed by hand: Σ_k |C A^k B|² + |D|².
  for (int c = 0; c < kChannels; ++c) {
    double sum = lin.D.col(c).squaredNorm();
    Vec4 x = lin.B.col(c);
    for (int k = 0; k < 2000; ++k, x = lin.A * x) sum += (lin.C * x).squaredNorm();
    EXPECT_NEAR(g.norm[c], std::sqrt(sum), 1e-9 * std::sqrt(sum));
  }
  EXPECT_GT(g.norm[0], 0.0);
}

TEST(Mfpt, EstimateCountsCensoredWalks) {
  std::vector<FirstPassage> w(100, FirstPassage{99, true});
  w.push_back({500, false});
  const MfptEstimate e = estimate_mfpt(w);
  EXPECT_EQ(e.falls, 100u);
  EXPECT_EQ(e.capped, 1u);
  EXPECT_DOUBLE_EQ(e.mfpt, (100.0 * 100 + 500) / 100);
  EXPECT_LT(e.lo, e.mfpt);
  EXPECT_GT(e.hi, e.mfpt);
}

// Reduced size (100 walks; the chain's default 11³ mesh on the three leading principal axes):
// the chain's expected steps to failure from the gait lie in the Monte Carlo 95 % interval, the
// chain rises as the mesh is refined (7³ below 11³: multilinear transitions add a little spread
// per step, which shrinks with the spacing), and 1/(1 − λ2) (from the quasi-stationary
// distribution, which has left the gait's safe start) lies below the expected steps from the gait.
TEST(Mfpt, MonteCarloAndMarkovChainAgreeAtTwoMillimetres) {
  const sim::Walker w(BipedParams{}, ReferenceParams{}, [] {
    sim::SimOptions o;
    o.scuffing = sim::Scuffing::Ignored;
    o.measure_work = false;  // as the mfpt study's walks
    return o;
  }());
  const double sigma = 0.002;
  std::vector<FirstPassage> walks;
  for (std::uint64_t i = 0; i < 100; ++i) walks.push_back(first_passage(w, nominal_lin().x_star, 1, i, sigma, 500));
  const MfptEstimate mc = estimate_mfpt(walks);
  ASSERT_GE(mc.falls, 10u);
  MarkovOptions o;
  const MarkovResult mk = markov_mfpt(w, nominal_lin(), sigma, o);
  EXPECT_GE(mk.mfpt_from_gait, mc.lo);
  EXPECT_LE(mk.mfpt_from_gait, mc.hi);
  EXPECT_LT(mk.mfpt, mk.mfpt_from_gait);
  EXPECT_GT(mk.lambda2, 0.8);
  o.res = 7;
  EXPECT_LT(markov_mfpt(w, nominal_lin(), sigma, o).mfpt_from_gait, mk.mfpt_from_gait);
}
