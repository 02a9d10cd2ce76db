// Frames per second of the video pipeline at 1280x720, the old defaults (veryfast, swscale,
// whole-frame supersampling 2) beside the ones now in force, in one run: rendering alone, and the
// whole driver (render_walk_video: rendering, RGB->YUV conversion and H.264 encoding of
// two-second clips, set-up and flush included). Each encoded row also reports the bit rate and
// the PSNR of decoded frames against the rendered ones, so a faster setting that costs quality
// shows it; each 3-D rendering row the PSNR of its frames against supersampling 4 over the whole
// frame (anti-aliasing quality).
//   bench_video --benchmark_min_time=2
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>

#include "synthetic_walk.hpp"
#include "video/encoder.hpp"
#include "video/frame2d.hpp"
#include "video/frame3d.hpp"
#include "video/probe.hpp"
#include "video/walk_video.hpp"

namespace kneewalk::video {
namespace {

constexpr int kWidth = 1280, kHeight = 720, kFps = 60;

const std::vector<AnimationSample>& walk() {
  static const auto samples = testing::synthetic_walk(10.0, kFps);
  return samples;
}

// A named pipeline configuration: the encoder's options and the 3-D supersampling.
struct Setting {
  const char* name;
  EncoderOptions encoder;
  int supersample;
  Supersampling supersampling = VideoOptions{}.supersampling;
};

// Every field the old defaults had, spelled out: the struct's defaults are the new ones.
EncoderOptions before_encoder() {
  EncoderOptions e;
  e.preset = "veryfast";
  e.tune = "";
  e.crf = 23;
  e.converter = EncoderOptions::Converter::Swscale;
  e.threads = 1;
  return e;
}

EncoderOptions with(const char* preset, EncoderOptions::Converter c, int threads = 1, const char* tune = "",
                    int crf = 23) {
  EncoderOptions e;
  e.preset = preset;
  e.converter = c;
  e.threads = threads;
  e.tune = tune;
  e.crf = crf;
  return e;
}

// arg 1 of the benchmarks below indexes this table: the old and the new defaults, then the
// alternatives the new ones were chosen from.
const Setting kSettings[] = {
    {"before (veryfast crf 23, swscale, supersample 2)", before_encoder(), 2, Supersampling::Whole},
    {"after (defaults)", EncoderOptions{}, VideoOptions{}.supersample},
    {"veryfast crf 23, native conversion", with("veryfast", EncoderOptions::Converter::Native, 1, "", 23), 2},
    {"superfast crf 23", with("superfast", EncoderOptions::Converter::Native, 1, "", 23), 2},
    {"superfast crf 23 zerolatency", with("superfast", EncoderOptions::Converter::Native, 1, "zerolatency", 23), 2},
    {"superfast crf 23 zerolatency, 2 threads",
     with("superfast", EncoderOptions::Converter::Native, 2, "zerolatency", 23), 2},
    {"ultrafast crf 23", with("ultrafast", EncoderOptions::Converter::Native, 1, "", 23), 2},
    {"defaults, supersample 1", EncoderOptions{}, 1},
    {"defaults, supersample 2 over the whole frame", EncoderOptions{}, 2, Supersampling::Whole},
};

// arg 0: view (0 = 2-D, 1 = 3-D); arg 1: the setting.
std::string name_of(const benchmark::State& state) {
  const Setting& s = kSettings[state.range(1)];
  return std::string(state.range(0) == 0 ? "2-D, " : "3-D, ") + s.name;
}

void BM_Render(benchmark::State& state) {
  const Setting& s = kSettings[state.range(1)];
  std::unique_ptr<FrameRenderer> renderer;
  if (state.range(0) == 0)
    renderer = std::make_unique<Renderer2D>(walk(), kWidth, kHeight);
  else
    renderer = std::make_unique<Renderer3D>(walk(), kWidth, kHeight, s.supersample, s.supersampling);
  std::vector<std::uint8_t> frame(std::size_t(4) * kWidth * kHeight);
  std::size_t k = 0;
  const std::clock_t c0 = std::clock();  // process CPU time: llvmpipe rasterises on threads of its own
  for (auto _ : state) {
    renderer->render(k, frame.data(), 4 * kWidth);
    k = (k + 1) % renderer->size();
    benchmark::DoNotOptimize(frame.data());
  }
  state.counters["cpu_ms/frame"] = 1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC / double(state.iterations());
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  if (state.range(0) == 1) {
    // Anti-aliasing quality (after the timed loop): RGB PSNR against supersampling 4 over the
    // whole frame.
    Renderer3D reference(walk(), kWidth, kHeight, 4, Supersampling::Whole);
    std::vector<std::uint8_t> ref(frame.size());
    double sse = 0.0, n = 0.0;
    for (int i : {15, 60, 105, 300, 500}) {
      renderer->render(std::size_t(i), frame.data(), 4 * kWidth);
      reference.render(std::size_t(i), ref.data(), 4 * kWidth);
      for (std::size_t j = 0; j < frame.size(); ++j)
        if (j % 4 != 3) sse += std::pow(double(frame[j]) - double(ref[j]), 2), n += 1.0;
    }
    state.counters["PSNR_vs_ss4_dB"] = 10.0 * std::log10(255.0 * 255.0 * n / sse);
  }
  state.SetLabel(state.range(0) == 0 ? "2-D" : "3-D, " + std::string(s.name));
}

// PSNR [dB] of decoded frames of `path` against the same frames rendered anew.
double psnr(const std::string& path, const std::vector<AnimationSample>& clip, const VideoOptions& opt) {
  std::unique_ptr<FrameRenderer> renderer;
  if (opt.view == VideoOptions::TwoD)
    renderer = std::make_unique<Renderer2D>(clip, kWidth, kHeight);
  else
    renderer = std::make_unique<Renderer3D>(clip, kWidth, kHeight, opt.supersample, opt.supersampling);
  std::vector<std::uint8_t> frame(std::size_t(4) * kWidth * kHeight);
  double sse = 0.0, n = 0.0;
  for (int k : {15, 60, 105}) {
    renderer->render(std::size_t(k), frame.data(), 4 * kWidth);
    const RgbImage img = decode_frame_rgb(path, k);
    for (std::size_t i = 0; i < std::size_t(kWidth) * kHeight; ++i)
      for (int c = 0; c < 3; ++c) {
        const double d = double(frame[4 * i + c]) - double(img.rgb[3 * i + c]);
        sse += d * d;
        n += 1.0;
      }
  }
  return 10.0 * std::log10(255.0 * 255.0 / (sse / n));
}

// The whole driver on two-second clips, encoding overlapped with rendering as the CLI runs it.
void BM_Video(benchmark::State& state) {
  static const std::vector<AnimationSample> clip(walk().begin(), walk().begin() + 2 * kFps);
  const Setting& s = kSettings[state.range(1)];
  VideoOptions opt;
  opt.out =
      (std::filesystem::temp_directory_path() / ("kneewalk_bench_walk_" + std::to_string(getpid()) + ".mp4")).string();
  opt.width = kWidth;
  opt.height = kHeight;
  opt.fps = kFps;
  opt.view = state.range(0) == 0 ? VideoOptions::TwoD : VideoOptions::ThreeD;
  opt.supersample = s.supersample;
  opt.supersampling = s.supersampling;
  opt.encoder = s.encoder;
  // Process CPU time, all threads: on a busy machine the wall-clock fps understates what the
  // pipeline can do; cpu_ms/frame is the work per frame whoever else runs.
  const std::clock_t c0 = std::clock();
  for (auto _ : state) render_walk_video(clip, opt);
  const double cpu_ms = 1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double frames = double(state.iterations() * std::int64_t(clip.size()));
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["cpu_ms/frame"] = cpu_ms / frames;
  state.counters["kbit/s"] = 8e-3 * double(std::filesystem::file_size(opt.out)) / (double(clip.size()) / kFps);
  state.counters["PSNR_dB"] = psnr(opt.out, clip, opt);
  std::remove(opt.out.c_str());
  state.SetLabel(name_of(state));
}

BENCHMARK(BM_Render)
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({1, 7})
    ->Args({1, 8})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// The before/after rows first, so a short run (--benchmark_filter='BM_Video/./[01]/') has them.
BENCHMARK(BM_Video)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({0, 2})
    ->Args({0, 3})
    ->Args({0, 4})
    ->Args({0, 5})
    ->Args({0, 6})
    ->Args({1, 7})
    ->Args({1, 8})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace kneewalk::video

BENCHMARK_MAIN();
