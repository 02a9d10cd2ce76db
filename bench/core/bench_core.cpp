// Cost of the building blocks: one walking step (a Poincaré map evaluation) at the walking
// tolerance and at Newton's, and the whole fixed-point solve.
#include <benchmark/benchmark.h>

#include "analysis/gait.hpp"

using namespace kneewalk;

static void BM_Step(benchmark::State& state) {
  sim::SimOptions opt;
  opt.tol.abs = opt.tol.rel = std::pow(10.0, -static_cast<double>(state.range(0)));
  opt.measure_work = state.range(1) != 0;
  const sim::Walker w(BipedParams{}, ReferenceParams{}, opt);
  const Vec3 x = analysis::paper_fixed_point();
  for (auto _ : state) benchmark::DoNotOptimize(analysis::poincare_map(w, x));
  state.SetLabel("tol 1e-" + std::to_string(state.range(0)) + (opt.measure_work ? " +work" : ""));
}
BENCHMARK(BM_Step)->Args({8, 0})->Args({10, 0})->Args({10, 1})->Args({12, 0})->Unit(benchmark::kMicrosecond);

static void BM_FixedPoint(benchmark::State& state) {
  const sim::Walker w(BipedParams{}, ReferenceParams{});
  for (auto _ : state) benchmark::DoNotOptimize(analysis::find_gait(w, {-0.25, 1.1, 0.93}));
}
BENCHMARK(BM_FixedPoint)->Unit(benchmark::kMillisecond);

static void BM_Dynamics(benchmark::State& state) {
  const KneedBiped model(BipedParams{});
  const KneeReference f = knee_reference(ReferenceParams{}, 0.5);
  double a = -0.2;
  for (auto _ : state) {
    benchmark::DoNotOptimize(constrained_motion(model, a, 0.2, 1.0, 0.9, f));
    a += 1e-9;
  }
}
BENCHMARK(BM_Dynamics)->Unit(benchmark::kNanosecond);

BENCHMARK_MAIN();
