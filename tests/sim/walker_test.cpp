// The hybrid simulator: energy balance along the flow, precise heel strike, typed outcomes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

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
  EXPECT_LT(r.knee_lock_loss, 1e-9);  // the reference reaches the lock at zero velocity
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

TEST(Walker, OptionsPassedPerCallIntegrateAsTheWalkersOwn) {
  // A step at the walker's options and the same step with those options passed at the call
  // are one computation: the same bits, with and without sensitivities.
  SimOptions loose;
  loose.tol.abs = loose.tol.rel = 1e-4;
  loose.tol.max_dt = 0.2;  // the default 0.02 alone keeps a step accurate far below 1e-4
  const Walker w(BipedParams{}, ReferenceParams{}, loose);
  const StepResult own = w.step(from_section(kFixed)), passed = w.step(loose, from_section(kFixed));
  ASSERT_EQ(own.outcome, Outcome::Walked);
  EXPECT_EQ(own.next.th, passed.next.th);
  EXPECT_EQ(own.next.dth, passed.next.dth);
  EXPECT_EQ(own.duration, passed.duration);
  EXPECT_EQ(own.knee_work, passed.knee_work);
  StepSensitivity own_d, passed_d;
  const StepResult own_s = w.step_with_sensitivity(kFixed, true, own_d);
  const StepResult passed_s = w.step_with_sensitivity(loose, kFixed, true, passed_d);
  EXPECT_EQ(own_s.next.dth, passed_s.next.dth);
  EXPECT_EQ(own_d.next, passed_d.next);

  // Tighter tolerances at the call integrate closer to a 1e-13 reference than the walker's own,
  // and the walker's own options are left as they were.
  SimOptions tight = loose, reference = loose;
  tight.tol.abs = tight.tol.rel = 1e-10;
  reference.tol.abs = reference.tol.rel = 1e-13;
  const StepResult precise = w.step(tight, from_section(kFixed)), exact = w.step(reference, from_section(kFixed));
  ASSERT_EQ(precise.outcome, Outcome::Walked);
  ASSERT_EQ(exact.outcome, Outcome::Walked);
  const double loose_error = (own.next.dth - exact.next.dth).cwiseAbs().maxCoeff();
  const double tight_error = (precise.next.dth - exact.next.dth).cwiseAbs().maxCoeff();
  EXPECT_NE(precise.next.dth, own.next.dth);
  EXPECT_LT(tight_error, 1e-2 * loose_error);
  EXPECT_EQ(w.options().tol.abs, 1e-4);
  EXPECT_EQ(w.step(from_section(kFixed)).next.dth, own.next.dth);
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
  EXPECT_TRUE(r.outcome == Outcome::Fell || r.outcome == Outcome::SettlingTimeViolated) << to_string(r.outcome);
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

// The split flow DOP853 runs (sim/dop853.hpp): each part against the plain flow it stands for.
namespace {
KneedSystem<>::State some_state(std::mt19937_64& gen) {
  std::uniform_real_distribution<double> angle(-0.6, 0.6), rate(-3.0, 3.0);
  return {angle(gen), angle(gen), rate(gen), rate(gen), 0.0};
}
bool same_bits(const KneedSystem<>::State& a, const KneedSystem<>::State& b) {
  return std::memcmp(a.data(), b.data(), sizeof a) == 0;
}
}  // namespace

TEST(SplitFlow, TimePartsAreTheReferenceToTheBit) {
  const ReferenceParams ref;
  const Walker w(BipedParams{}, ref);
  const auto sys = w.system();
  std::vector<double> ts = {0.0,
                            ref.delta,
                            std::nextafter(ref.delta, 0.0),
                            std::nextafter(ref.delta, 1.0),
                            ref.Tset,
                            std::nextafter(ref.Tset, 0.0),
                            std::nextafter(ref.Tset, 2.0)};
  for (int i = 0; i <= 120; ++i) ts.push_back(i * 0.01);  // an odd count: the last one alone
  std::vector<KneeReference> parts(ts.size());
  sys.time_parts(ts.data(), parts.data(), ts.size());
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const KneeReference f = knee_reference(ref, ts[i]);
    EXPECT_TRUE(parts[i].f == f.f && parts[i].df == f.df && parts[i].ddf == f.ddf) << ts[i];
  }
}

TEST(SplitFlow, AnchorFlowIsTheFlowToTheBitAndLeavesTheAnchorThere) {
  const Walker w(BipedParams{}, ReferenceParams{});
  const auto sys = w.system();
  std::mt19937_64 gen(7);
  for (int i = 0; i < 200; ++i) {
    const auto y = some_state(gen);
    const double t = 0.005 * i;
    KneedSystem<>::State plain, split;
    sys.flow(y, plain, t);
    KneedSystem<>::Anchor at;
    sys.anchor_flow(y, split, t, knee_reference(w.reference(), t), at);
    ASSERT_TRUE(same_bits(plain, split)) << t;
    const double th[3] = {y[0], y[1], y[1] + knee_reference(w.reference(), t).f};
    const AngleTrig tr(th);
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(at.th[j], th[j]);
      EXPECT_EQ(at.tr.sn[j], tr.sn[j]);
      EXPECT_EQ(at.tr.cs[j], tr.cs[j]);
    }
  }
}

// From an anchor, a nearby stage's flow agrees with the plain flow to rounding (the trig within
// 2^-52 absolute, amplified by the 2 × 2 solve); a stage too far from it is the plain flow.
TEST(SplitFlow, AnchoredFlowIsThePlainFlowWithinRoundingAndFarStagesArePlain) {
  const Walker w(BipedParams{}, ReferenceParams{});
  const auto sys = w.system();
  std::mt19937_64 gen(8);
  std::uniform_real_distribution<double> near(-0.3, 0.3);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    const auto y0 = some_state(gen);
    const double t0 = 0.004 * i, t = t0 + 0.01;
    KneedSystem<>::State k0, plain, anchored;
    KneedSystem<>::Anchor at;
    sys.anchor_flow(y0, k0, t0, knee_reference(w.reference(), t0), at);
    auto y = y0;
    y[0] += near(gen);
    y[1] += near(gen);
    sys.flow(y, plain, t);
    sys.flow(y, anchored, t, knee_reference(w.reference(), t), at);
    for (int r = 2; r < 4; ++r) worst = std::max(worst, std::abs(anchored[r] - plain[r]) / (1.0 + std::abs(plain[r])));
    y[0] = y0[0] + 0.6;  // beyond kSmallAngle
    sys.flow(y, plain, t);
    sys.flow(y, anchored, t, knee_reference(w.reference(), t), at);
    ASSERT_TRUE(same_bits(plain, anchored));
  }
  EXPECT_LT(worst, 1e-13);
}
