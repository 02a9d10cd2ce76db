// Fig. 15's basin at 101 × 101 per slice (30 603 initial conditions) on all cores (or
// $KNEEWALK_THREADS): wall time per figure and mean steps per point (the walk's step counts,
// predicted tail steps included). /1 predicts each member's tail (the default), /0 walks every
// step: the same classes and counts, the old path beside the new in one run.
//   build/bench/basin/bench_basin [--res=N] [--benchmark_min_time=...]
#include <benchmark/benchmark.h>

#include <cstring>
#include <cstdlib>

#include "analysis/basin.hpp"
#include "analysis/parallel.hpp"

using namespace kneewalk;
using namespace kneewalk::analysis;

namespace {
int g_res = 101;

void BM_Fig15Basin(benchmark::State& state) {
  BasinSetup setup;
  setup.basin.predict_tail = state.range(0) != 0;
  const BasinModel m = make_basin_model(setup);
  std::vector<BasinGrid> grids;
  for (char c : {'a', 'b', 'c'}) grids.push_back(paper_slice(c, m.gait.fp.x, g_res));
  const unsigned threads = thread_count(0);
  double steps = 0, points = 0, members = 0;
  for (auto _ : state) {
    steps = points = members = 0;
    for (const auto& g : grids) {
      const auto idx = shard_indices(g.size(), {});
      for (const BasinPoint& p : classify_points(m.classifier, g, idx, threads)) {
        steps += p.steps;
        members += p.cls == BasinClass::Basin;
        ++points;
      }
    }
  }
  state.counters["points"] = points;
  state.counters["steps_per_point"] = steps / points;
  state.counters["basin_share"] = members / points;
  state.counters["threads"] = threads;
}
BENCHMARK(BM_Fig15Basin)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--res=", 6) == 0) g_res = std::atoi(argv[i] + 6);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
