// The telescopic-leg gait of Fig. 4: fixed point and energy restoration (paper/telescopic.toml).
#include <gtest/gtest.h>

#include <cstdio>

#include "analysis/telescopic_gait.hpp"
#include "compute/telescopic_config.hpp"
#include "study/telescopic.hpp"
#include "sim/telescopic_walker.hpp"

using namespace kneewalk;

namespace {
sim::TelescopicWalker walker(double tol = 1e-12) {
  // The assumed parameters, from the one file that sets them (named by Fig. 4's spec).
  return study::telescopic::walker(
      figures::telescopic_setup(figures::Spec::load(std::string(KNEEWALK_SOURCE_DIR) + "/paper/specs/fig04.toml")),
      tol);
}
const Eigen::Vector3d kGuess{-0.0674, 0.4138, 0.3426};
}  // namespace

TEST(TelescopicGait, FixedPointIsStableAndMeetsTheSettlingTime) {
  const auto w = walker();
  const auto fp = analysis::find_telescopic_gait(w, kGuess);
  ASSERT_TRUE(fp.converged);
  EXPECT_LT(fp.residual, 1e-10);
  EXPECT_TRUE(fp.stable());
  EXPECT_LT(fp.spectral_radius(), 0.95);
  EXPECT_NEAR(fp.x[0], kGuess[0], 1e-3);
  const sim::TelescopicStep s = w.step(sim::telescopic_from_section(fp.x));
  EXPECT_EQ(s.outcome, sim::Outcome::Walked);
  EXPECT_GE(s.duration, w.reference().Tset);
  EXPECT_GT(s.step_length, 0.0);
}

TEST(TelescopicGait, PumpingRestoresTheHeelStrikeLoss) {
  const auto w = walker();
  const auto fp = analysis::find_telescopic_gait(w, kGuess);
  ASSERT_TRUE(fp.converged);
  const sim::TelescopicStep s = w.step(sim::telescopic_from_section(fp.x));
  EXPECT_GT(s.impact_loss, 0.0);
  EXPECT_GT(s.pumping_work, 0.0);
  EXPECT_NEAR(s.pumping_work, s.impact_loss, 1e-8);
  // Energy bookkeeping over the step, and the rise while the leg shortens.
  EXPECT_NEAR(s.energy_before_impact - s.energy_start, s.pumping_work, 1e-9);
  EXPECT_GT(s.shortening_work, s.pumping_work);
  std::printf(
      "fixed point %.6f %.6f %.6f, T = %.5f s, step %.5f m, work %.6f J (shortening %.6f J), loss %.6f J, "
      "E0 %.6f J, mu %.5f, %.5f%+.5fi\n",
      fp.x[0], fp.x[1], fp.x[2], s.duration, s.step_length, s.pumping_work, s.shortening_work, s.impact_loss,
      s.energy_start, fp.multipliers[0].real(), fp.multipliers[1].real(), fp.multipliers[1].imag());
}

TEST(TelescopicGait, SustainedWalkingFromAFarStart) {
  // From a start with three times the gait's step angle the walker settles onto the gait.
  const auto w = walker(1e-10);
  const sim::TelescopicWalk r = sim::walk(w, sim::telescopic_from_section({-0.2, 1.0, 0.3}), 80);
  ASSERT_EQ(r.outcome, sim::Outcome::Walked);
  EXPECT_NEAR(r.steps.back().next.th[0], kGuess[0], 2e-3);
}
