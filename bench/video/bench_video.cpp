// Frames per second of the video pipeline at 1280x720: rendering alone, and rendering plus
// H.264 encoding of whole one-second clips (encoder set-up and flush included).
//   bench_video --benchmark_min_time=2
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>

#include "synthetic_walk.hpp"
#include "video/encoder.hpp"
#include "video/frame2d.hpp"
#include "video/frame3d.hpp"
#include "video/walk_video.hpp"

namespace kneewalk::video {
namespace {

constexpr int kWidth = 1280, kHeight = 720, kFps = 60;

const std::vector<AnimationSample>& walk() {
  static const auto samples = testing::synthetic_walk(10.0, kFps);
  return samples;
}

// arg 0: view (0 = 2-D, 1 = 3-D); arg 1: 3-D supersampling factor.
std::unique_ptr<FrameRenderer> make_renderer(const benchmark::State& state) {
  if (state.range(0) == 0) return std::make_unique<Renderer2D>(walk(), kWidth, kHeight);
  return std::make_unique<Renderer3D>(walk(), kWidth, kHeight, int(state.range(1)));
}

void label(benchmark::State& state, std::int64_t frames) {
  state.counters["fps"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
  state.SetLabel(state.range(0) == 0 ? "2-D" : "3-D supersample " + std::to_string(state.range(1)));
}

void BM_Render(benchmark::State& state) {
  const auto renderer = make_renderer(state);
  std::vector<std::uint8_t> frame(std::size_t(4) * kWidth * kHeight);
  std::size_t k = 0;
  for (auto _ : state) {
    renderer->render(k, frame.data(), 4 * kWidth);
    k = (k + 1) % renderer->size();
    benchmark::DoNotOptimize(frame.data());
  }
  label(state, state.iterations());
}

void BM_RenderEncode(benchmark::State& state) {
  const auto renderer = make_renderer(state);
  std::vector<std::uint8_t> frame(std::size_t(4) * kWidth * kHeight);
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("kneewalk_bench_" + std::to_string(getpid()) + ".mp4"))
                              .string();
  std::size_t k = 0;
  for (auto _ : state) {
    VideoEncoder encoder(out, kWidth, kHeight, kFps);
    for (int i = 0; i < kFps; ++i, k = (k + 1) % renderer->size()) {
      renderer->render(k, frame.data(), 4 * kWidth);
      encoder.push_frame(frame.data(), 4 * kWidth);
    }
    encoder.finish();
  }
  std::remove(out.c_str());
  label(state, state.iterations() * kFps);
}

// The whole driver, render_walk_video, on two-second clips: arg 2 = 1 overlaps encoding (its
// own thread) with rendering, 0 alternates them on one thread; arg 3: x264 threads.
void BM_WalkVideo(benchmark::State& state) {
  static const std::vector<AnimationSample> clip(walk().begin(), walk().begin() + 2 * kFps);
  VideoOptions opt;
  opt.out = (std::filesystem::temp_directory_path() /
             ("kneewalk_bench_walk_" + std::to_string(getpid()) + ".mp4"))
                .string();
  opt.width = kWidth;
  opt.height = kHeight;
  opt.fps = kFps;
  opt.view = state.range(0) == 0 ? VideoOptions::TwoD : VideoOptions::ThreeD;
  opt.supersample = int(state.range(1));
  opt.overlap = state.range(2) != 0;
  opt.encoder.threads = int(state.range(3));
  // Process CPU time, all threads: on a busy machine the wall-clock fps understates what the
  // pipeline can do; cpu_ms/frame is the work per frame whoever else runs.
  const std::clock_t c0 = std::clock();
  for (auto _ : state) render_walk_video(clip, opt);
  const double cpu_ms = 1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC;
  std::remove(opt.out.c_str());
  label(state, state.iterations() * std::int64_t(clip.size()));
  state.counters["cpu_ms/frame"] = cpu_ms / double(state.iterations() * clip.size());
  state.SetLabel((state.range(0) == 0 ? std::string("2-D")
                                      : "3-D supersample " + std::to_string(state.range(1))) +
                 (opt.overlap ? ", overlapped" : ", sequential") + ", x264 threads " +
                 std::to_string(opt.encoder.threads));
}

BENCHMARK(BM_Render)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RenderEncode)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_WalkVideo)
    ->Args({0, 1, 0, 1})
    ->Args({0, 1, 1, 1})
    ->Args({0, 1, 1, 2})
    ->Args({1, 2, 0, 1})
    ->Args({1, 2, 1, 1})
    ->Args({1, 2, 1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace kneewalk::video

BENCHMARK_MAIN();
