#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/event_integrator.hpp"

using namespace kneewalk::sim;
using State = std::array<double, 2>;

// Harmonic oscillator x'' = −x from x = 1: x = cos t crosses zero downward at π/2.
TEST(EventIntegrator, LocatesCrossingOnDenseOutputFarBelowStepSize) {
  auto sys = [](const State& y, State& dy, double) { dy = {y[1], -y[0]}; };
  auto witness = [](double, const State& y) { return std::array<double, 1>{y[0]}; };
  Tolerances tol;
  tol.abs = tol.rel = 1e-12;
  tol.max_dt = 0.3;  // steps far larger than the required event accuracy
  const auto end = integrate_segment(
      sys, State{1.0, 0.0}, 0.0, 10.0, witness, std::array<Crossing, 1>{Crossing::Down},
      [](int, double, const State&) { return true; }, [](double, double, auto&) {}, tol);
  ASSERT_EQ(end.event, 0);
  EXPECT_NEAR(end.t, std::numbers::pi / 2, 1e-11);
  EXPECT_NEAR(end.y[0], 0.0, 1e-11);
}

TEST(EventIntegrator, NonTerminalEventsAreReportedInOrderAndObserverCoversTheRange) {
  auto sys = [](const State& y, State& dy, double) { dy = {y[1], -y[0]}; };
  auto witness = [](double, const State& y) { return std::array<double, 2>{y[0], y[1]}; };
  std::vector<std::pair<int, double>> events;
  double covered = 0.0, last = 0.0;
  const auto end = integrate_segment(
      sys, State{1.0, 0.0}, 0.0, 7.0, witness, std::array<Crossing, 2>{Crossing::Up, Crossing::Up},
      [&](int i, double t, const State&) {
        events.push_back({i, t});
        return false;
      },
      [&](double a, double b, auto&) {
        EXPECT_NEAR(a, last, 1e-15);  // contiguous pieces
        covered += b - a;
        last = b;
      },
      Tolerances{});
  EXPECT_EQ(end.event, -1);
  EXPECT_NEAR(covered, 7.0, 1e-12);
  // x = cos t rises through 0 at 3π/2; ẋ = −sin t rises through 0 at π.
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].first, 1);
  EXPECT_NEAR(events[0].second, std::numbers::pi, 1e-9);
  EXPECT_EQ(events[1].first, 0);
  EXPECT_NEAR(events[1].second, 1.5 * std::numbers::pi, 1e-9);
}
