// Wall time of the parameter studies at the figures' resolution (step 0.01, R = 0.45/0.50/0.55).
// Threads: KNEEWALK_THREADS or all cores. Run: build/bench/sweep/bench_sweep
#include <benchmark/benchmark.h>

#include "analysis/parallel.hpp"
#include "analysis/sweep.hpp"

using namespace kneewalk::analysis;

namespace {
SweepSpec study(int which) {
  SweepSpec s;
  s.step = 0.01;
  if (which == 0) {  // Fig. 12
    s.param = SweepParam::A2, s.from = 0.30, s.to = 0.55, s.continuation.scuffing = kneewalk::sim::Scuffing::EndsStep;
  } else if (which == 1) {  // Fig. 13
    s.param = SweepParam::Am, s.from = 1.0, s.to = 1.5, s.continuation.scuffing = kneewalk::sim::Scuffing::Ignored;
  } else {  // Fig. 14
    s.param = SweepParam::Delta, s.from = 0.05, s.to = 0.40, s.continuation.scuffing = kneewalk::sim::Scuffing::Ignored;
  }
  return s;
}

void BM_Study(benchmark::State& state) {
  const SweepSpec s = study(static_cast<int>(state.range(0)));
  std::size_t values = 0;
  for (auto _ : state) {
    const SweepResult r = run_sweep(s);
    values = r.grid.size() * r.spec.radii.size();
    benchmark::DoNotOptimize(r.values.data());
  }
  state.counters["values"] = static_cast<double>(values);
  state.counters["threads"] = thread_count(0);
}

void BM_AllThree(benchmark::State& state) {
  for (auto _ : state)
    for (int k = 0; k < 3; ++k) benchmark::DoNotOptimize(run_sweep(study(k)).values.data());
  state.counters["threads"] = thread_count(0);
}
}  // namespace

BENCHMARK(BM_Study)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->ArgNames({"fig12_a2|fig13_Am|fig14_delta"})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(BM_AllThree)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
