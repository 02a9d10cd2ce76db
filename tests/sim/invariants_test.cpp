// The invariants between the value step and the variational steps, which the rest of the code
// relies on and which used to be stated only in comments. The variational systems' witnesses are
// the plain system's to the bit (the same events, found at the same states); their flow's value
// block is the plain flow's formula evaluated in dual numbers, equal to rounding; so the
// variational step's values are the plain step's to the integration tolerance, and a fixed
// point, its multipliers and its sensitivities describe the same orbit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "analysis/gait.hpp"
#include "sim/walker.hpp"

using namespace kneewalk;
using namespace kneewalk::sim;

namespace invariants {

constexpr double kEps = std::numeric_limits<double>::epsilon();

template <int K>
typename KneedSystem<K>::State with_columns(const KneedSystem<>::State& value, std::mt19937_64& gen) {
  typename KneedSystem<K>::State y{};
  std::copy(value.begin(), value.end(), y.begin());
  std::uniform_real_distribution<double> any(-1.0, 1.0);
  for (std::size_t i = value.size(); i < y.size(); ++i) y[i] = any(gen);  // Φ: anything at all
  return y;
}

template <int K>
void expect_variational_system_is_the_plain_one(int seed) {
  const ReferenceParams ref;
  const KneedBiped model(BipedParams{});
  const SimOptions opt;
  const KneedSystem<> plain(model, ref, opt);
  const KneedSystem<K> variational(model, ref, opt);
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> angle(-0.6, 0.6), rate(-3.0, 3.0);
  for (int i = 0; i < 200; ++i) {
    const KneedSystem<>::State y{angle(gen), angle(gen), rate(gen), rate(gen), 0.0};
    const auto yk = with_columns<K>(y, gen);
    const double t = 0.005 * i;  // through δ, T_set and beyond
    KneedSystem<>::State dy;
    typename KneedSystem<K>::State dyk;
    plain.flow(y, dy, t);
    variational.flow(yk, dyk, t);
    // About a hundred rounded operations each, in another order: 128 ε of the larger of 1 and
    // the value bounds their difference.
    for (int r = 0; r < 5; ++r)
      ASSERT_LE(std::abs(dy[r] - dyk[r]), 128 * kEps * std::max(1.0, std::abs(dy[r]))) << "row " << r << ", t = " << t;
    const auto w = plain.witnesses(t, y), wk = variational.witnesses(t, yk);
    ASSERT_EQ(std::memcmp(w.data(), wk.data(), sizeof w), 0) << "witnesses at t = " << t << ", K = " << K;
  }
}

TEST(Invariants, TheSectionSystemsWitnessesAreThePlainOnesAndItsFlowToRounding) {
  expect_variational_system_is_the_plain_one<kSectionColumns>(11);
}

TEST(Invariants, TheParameterSystemsWitnessesAreThePlainOnesAndItsFlowToRounding) {
  expect_variational_system_is_the_plain_one<kSectionColumns + kParamColumns>(12);
}

// The variational step shares the stepper's error control with its columns, so its values are
// the plain step's to the integration tolerance (1e-10 relative and absolute here), not to the
// last bit. 1e-8 leaves two orders for the error accumulated over the step's ~50 stepper steps.
TEST(Invariants, TheVariationalStepsValuesAreThePlainStepsToTheTolerance) {
  const Walker w(BipedParams{}, ReferenceParams{});
  const Vec3 x = analysis::paper_fixed_point();
  const StepResult plain = w.step(from_section(x));
  for (const bool parameters : {false, true}) {
    StepSensitivity d;
    const StepResult v = w.step_with_sensitivity(x, parameters, d);
    ASSERT_EQ(v.outcome, plain.outcome);
    EXPECT_NEAR(v.duration, plain.duration, 1e-8);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(v.next.th[j], plain.next.th[j], 1e-8) << j;
      EXPECT_NEAR(v.next.dth[j], plain.next.dth[j], 1e-8) << j;
    }
    EXPECT_NEAR(v.hip_advance, plain.hip_advance, 1e-8);
  }
}

}  // namespace invariants
