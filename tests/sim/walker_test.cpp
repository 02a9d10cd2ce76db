// The hybrid simulator: energy balance along the flow, precise heel strike, typed outcomes.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/gait.hpp"
#include "sim/walker.hpp"

using namespace kneewalk;
using namespace kneewalk::sim;

namespace {
const Vec3 kFixed = analysis::paper_fixed_point();

std::vector<Sample> record(const Walker& w, const Vec3& start, int steps, double dt) {
  std::vector<Sample> out;
  Sampler s;
  s.dt = dt;
  s.emit = [&](const Sample& x) { out.push_back(x); };
  walk(w, from_section(start), steps, &s);
  return out;
}
}  // namespace

TEST(Walker, EnergyRateEqualsKneePower) {
  const Walker w(BipedParams{}, ReferenceParams{});
  const double dt = 1e-3;
  const auto s = record(w, kFixed, 1, dt);
  ASSERT_GT(s.size(), 800u);
  double worst = 0.0, peak = 0.0;
  for (std::size_t k = 1; k + 1 < s.size(); ++k) {
    if (s[k + 1].step != s[k - 1].step) continue;
    const double dE = (s[k + 1].energy - s[k - 1].energy) / (2 * dt);
    const double power = s[k].torque * (s[k].state.dth[2] - s[k].state.dth[1]);
    worst = std::max(worst, std::abs(dE - power));
    peak = std::max(peak, std::abs(power));
  }
  EXPECT_GT(peak, 1.0);  // the knee really pumps
  EXPECT_LT(worst, 1e-3 * peak);
}

TEST(Walker, PassiveFlowWithLockedKneeConservesEnergy) {
  ReferenceParams ref;
  ref.Am = 0.0;  // no flexion: the knee torque only holds the knee straight, doing no work
  SimOptions opt;
  opt.scuffing = sim::Scuffing::Ignored;
  const Walker w(BipedParams{}, ref, opt);
  const auto s = record(w, kFixed, 1, 1e-3);
  ASSERT_GT(s.size(), 100u);
  for (const auto& x : s) EXPECT_NEAR(x.energy, s.front().energy, 1e-8);
}

TEST(Walker, HeelStrikeIsLocatedOnTheDenseOutput) {
  const Walker w(BipedParams{}, ReferenceParams{});
  const StepResult r = w.step(from_section(kFixed));
  ASSERT_EQ(r.outcome, Outcome::Walked);
  const Vec3& th = r.before_impact.th;
  EXPECT_NEAR(clearance(w.model(), th), 0.0, 1e-12);
  EXPECT_NEAR(th[0] + th[1], 0.0, 1e-11);  // straight, equal legs: the symmetric posture
  EXPECT_NEAR(th[1], th[2], 1e-15);        // knee locked
  EXPECT_GE(r.duration, ReferenceParams{}.Tset);
  EXPECT_GT(swing_foot_lead(w.model(), th), 0.0);
  EXPECT_LT(r.knee_lock_loss, 1e-9);       // the reference reaches the lock at zero velocity
  EXPECT_GT(r.impact_loss, 0.0);
}

TEST(Walker, SamplesAreAtExactTimesAcrossSteps) {
  const Walker w(BipedParams{}, ReferenceParams{});
  const auto s = record(w, kFixed, 3, 0.01);
  ASSERT_GT(s.size(), 250u);
  for (std::size_t k = 1; k < s.size(); ++k) {
    EXPECT_NEAR(s[k].t - s[k - 1].t, 0.01, 1e-9);
    EXPECT_GE(s[k].step, s[k - 1].step);
  }
  EXPECT_EQ(s.back().step, 2);
}

TEST(Walker, Deterministic) {
  const Walker w(BipedParams{}, ReferenceParams{});
  const StepResult a = w.step(from_section(kFixed)), b = w.step(from_section(kFixed));
  EXPECT_EQ(a.next.th, b.next.th);
  EXPECT_EQ(a.next.dth, b.next.dth);
  EXPECT_EQ(a.duration, b.duration);
}

TEST(Walker, OutcomeSteppedBackWhenStanceLegTurnsBack) {
  const Walker w(BipedParams{}, ReferenceParams{});
  EXPECT_EQ(w.step(from_section({-0.2548, 0.3, 0.9})).outcome, Outcome::SteppedBack);
  EXPECT_EQ(w.step(from_section({-0.2548, -0.5, 0.9})).outcome, Outcome::SteppedBack);
}

TEST(Walker, OutcomeSettlingTimeViolatedWhenFootLandsBeforeTset) {
  ReferenceParams ref;
  ref.Tset = 2.0;  // far longer than a step
  ref.delta = 0.2;
  SimOptions opt;
  opt.scuffing = sim::Scuffing::Ignored;
  const Walker w(BipedParams{}, ref, opt);
  EXPECT_EQ(w.step(from_section(kFixed)).outcome, Outcome::SettlingTimeViolated);
}

TEST(Walker, OutcomeScuffedWithoutKneeBendOnlyWhenScuffingEndsTheStep) {
  ReferenceParams ref;
  ref.Am = 0.0;  // a straight, slowly swinging leg meets the ground before passing the stance leg
  const Vec3 slow_swing{-0.2548, 1.0992, 0.3};
  const Walker strict(BipedParams{}, ref);
  const StepResult a = strict.step(from_section(slow_swing));
  EXPECT_EQ(a.outcome, Outcome::Scuffed);
  EXPECT_TRUE(a.scuffed);
  SimOptions opt;
  opt.scuffing = sim::Scuffing::Ignored;
  const Walker lenient(BipedParams{}, ref, opt);
  const StepResult b = lenient.step(from_section(slow_swing));
  EXPECT_NE(b.outcome, Outcome::Scuffed);
  EXPECT_TRUE(b.scuffed);
}

TEST(Walker, OutcomeFellWhenStanceLegPassesHorizontal) {
  SimOptions opt;
  opt.scuffing = sim::Scuffing::Ignored;
  ReferenceParams ref;
  ref.Tset = 3.5;  // keeps the knee bent so no heel strike ends the fall first
  ref.delta = 0.0;
  ref.Am = 2.5;
  const Walker w(BipedParams{}, ref, opt);
  const StepResult r = w.step(from_section({-0.2548, 4.0, 0.0}));
  EXPECT_TRUE(r.outcome == Outcome::Fell || r.outcome == Outcome::SettlingTimeViolated)
      << to_string(r.outcome);
  EXPECT_TRUE(std::isfinite(r.duration));
}

TEST(Walker, OutcomeNoHeelStrikeWithinTimeLimit) {
  SimOptions opt;
  opt.max_step_time = 0.5;  // shorter than T_set
  const Walker w(BipedParams{}, ReferenceParams{}, opt);
  const StepResult r = w.step(from_section(kFixed));
  EXPECT_EQ(r.outcome, Outcome::NoHeelStrike);
  EXPECT_DOUBLE_EQ(r.duration, 0.5);
}

TEST(Walker, NeverProducesNaNOverAWideRangeOfStarts) {
  SimOptions opt;
  opt.scuffing = sim::Scuffing::Ignored;
  const Walker w(BipedParams{}, ReferenceParams{}, opt);
  for (double a = -0.6; a <= 0.01; a += 0.1)
    for (double v1 = 0.0; v1 <= 4.0; v1 += 1.0)
      for (double v2 = -3.0; v2 <= 3.0; v2 += 1.5) {
        const StepResult r = w.step(from_section({a, v1, v2}));
        EXPECT_TRUE(std::isfinite(r.duration));
        EXPECT_TRUE(r.before_impact.th.allFinite());
        if (r.outcome == Outcome::Walked) {
          EXPECT_TRUE(r.next.dth.allFinite());
        }
      }
}

TEST(Walker, RejectsImpossibleParameters) {
  BipedParams p;
  p.R = -1;
  EXPECT_THROW(Walker(p, ReferenceParams{}), ParameterError);
}

TEST(Walker, StepCapEndsTheStepAsIntegrationStalled) {
  // Bounded work: a segment that needs more steps than the cap ends, typed, where it got to.
  SimOptions opt;
  opt.tol.max_steps = 5;  // a walking step needs ~50 at the default tolerance
  const Walker w(BipedParams{}, ReferenceParams{}, opt);
  const StepResult r = w.step(from_section(kFixed));
  EXPECT_EQ(r.outcome, Outcome::IntegrationStalled);
  EXPECT_EQ(to_string(r.outcome), "integration-stalled");
  EXPECT_GT(r.duration, 0.0);
  EXPECT_LT(r.duration, ReferenceParams{}.delta);  // stopped in the first phase
  EXPECT_EQ(Walker(BipedParams{}, ReferenceParams{}).step(from_section(kFixed)).outcome, Outcome::Walked);
}

TEST(Walker, NonFiniteStateStallsInsteadOfRunningOn) {
  const Walker w(BipedParams{}, ReferenceParams{});
  const Vec3 start{std::nan(""), 1.0992, 0.9299};
  EXPECT_EQ(w.step(from_section(start)).outcome, Outcome::IntegrationStalled);
}

TEST(Walker, AbruptKneeFlexionEndsPromptlyWithEitherStepper) {
  // δ a hair below T_set bends the knee 1.2 rad in 1e-8 s (f̈ ~ 1e16): this used to reject
  // steps without end. Now it ends in a typed outcome, whichever stepper integrates it.
  ReferenceParams ref;
  ref.delta = ref.Tset - 1e-8;
  for (const Method m : {Method::Dop853, Method::Dopri5}) {
    SimOptions opt;
    opt.tol.method = m;
    const Walker w(BipedParams{}, ref, opt);
    const WalkResult r = walk(w, from_section(kFixed), 50);
    EXPECT_NE(r.outcome, Outcome::Walked);
  }
}

TEST(Walker, BriefTurnBackWithinOneStepIsStillSteppedBack) {
  // From here θ̇1 dips below zero for a few milliseconds near mid-swing and recovers: the stance
  // leg turned back. Both crossings can fall within one stepper step; the minimum of θ̇1 (a
  // sentinel event) still finds the turn-back, whichever stepper integrates it.
  for (const Method m : {Method::Dop853, Method::Dopri5}) {
    SimOptions opt;
    opt.scuffing = sim::Scuffing::Ignored;
    opt.measure_work = false;  // as the basin maps: nothing else keeps the steps short
    opt.tol.method = m;
    const Walker w(BipedParams{}, ReferenceParams{}, opt);
    const StepResult r = w.step(from_section({-0.2548, 1.26, 1.8}));
    EXPECT_EQ(r.outcome, Outcome::SteppedBack);
    EXPECT_NEAR(r.duration, 0.4326, 1e-3);
  }
}
