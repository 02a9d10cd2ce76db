// How long one 2x2 figure (lines, markers, legend, raster, stick diagram) takes
// to lay out and to render to each format, in memory (no disk).
#include <benchmark/benchmark.h>

#include "demo_figure.hpp"

namespace {

using kneewalk::plot::Format;

void BM_Layout(benchmark::State& state) {
  const kneewalk::plot::Figure fig = kneewalk::plot::demo::make_figure();
  for (auto _ : state) benchmark::DoNotOptimize(fig.layout());
}
BENCHMARK(BM_Layout)->Unit(benchmark::kMillisecond);

void BM_Render(benchmark::State& state) {
  const auto format = static_cast<Format>(state.range(0));
  const kneewalk::plot::Figure fig = kneewalk::plot::demo::make_figure();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string out = fig.render(format);
    bytes = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(format == Format::Png ? "png 300 dpi" : format == Format::Pdf ? "pdf" : "svg");
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_Render)
    ->Arg(static_cast<int>(Format::Png))
    ->Arg(static_cast<int>(Format::Pdf))
    ->Arg(static_cast<int>(Format::Svg))
    ->Unit(benchmark::kMillisecond);

}  // namespace
