// Cost of the building blocks: one walking step (a Poincaré map evaluation) at the walking
// tolerance and at Newton's, its variational (exact-Jacobian) version, and the whole fixed-point
// solve. The old path (Odeint's dopri5, Newton on Richardson differences) runs beside the new
// one (DOP853, Newton on the exact Jacobian) in the same process.
#include <benchmark/benchmark.h>

#include "analysis/gait.hpp"

using namespace kneewalk;

namespace {
sim::SimOptions options(int digits, bool work, sim::Method m) {
  sim::SimOptions opt;
  opt.tol.abs = opt.tol.rel = std::pow(10.0, -digits);
  opt.measure_work = work;
  opt.tol.method = m;
  return opt;
}
const char* name(sim::Method m) { return m == sim::Method::Dop853 ? "dop853" : "dopri5 (old)"; }
}  // namespace

// Args: tolerance digits, measure work, method (0: DOP853, 1: dopri5).
static void BM_Step(benchmark::State& state) {
  const auto m = static_cast<sim::Method>(state.range(2));
  const sim::SimOptions opt = options(static_cast<int>(state.range(0)), state.range(1) != 0, m);
  const sim::Walker w(BipedParams{}, ReferenceParams{}, opt);
  const Vec3 x = analysis::paper_fixed_point();
  for (auto _ : state) benchmark::DoNotOptimize(analysis::poincare_map(w, x));
  state.SetLabel("tol 1e-" + std::to_string(state.range(0)) + (opt.measure_work ? " +work " : " ") + name(m));
}
BENCHMARK(BM_Step)
    ->ArgsProduct({{8, 10, 12}, {0}, {0, 1}})
    ->Args({10, 1, 0})
    ->Args({10, 1, 1})
    ->Unit(benchmark::kMicrosecond);

// The step with its exact Jacobian (3 columns) or also the parameter columns (6).
static void BM_StepWithSensitivity(benchmark::State& state) {
  const sim::Walker w(BipedParams{}, ReferenceParams{}, options(12, false, sim::Method::Dop853));
  const Vec3 x = analysis::paper_fixed_point();
  const bool params = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(analysis::poincare_map_with_sensitivity(w, x, params));
  state.SetLabel(params ? "tol 1e-12, 6 columns" : "tol 1e-12, 3 columns");
}
BENCHMARK(BM_StepWithSensitivity)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// find_gait as it was: dopri5 maps at 1e-12, Newton on the Richardson-difference Jacobian.
static void BM_FixedPointOld(benchmark::State& state) {
  const sim::Walker w(BipedParams{}, ReferenceParams{}, options(10, true, sim::Method::Dopri5));
  const sim::Walker precise(BipedParams{}, ReferenceParams{}, options(12, false, sim::Method::Dopri5));
  const sim::Walker measured(BipedParams{}, ReferenceParams{}, options(12, true, sim::Method::Dopri5));
  auto P = [&](const Vec3& x) { return analysis::poincare_map(precise, x).next; };
  for (auto _ : state) {
    benchmark::DoNotOptimize(analysis::poincare_map(w, {-0.25, 1.1, 0.93}));
    const auto fp = analysis::newton_fixed_point<3>(P, Vec3(-0.25, 1.1, 0.93));
    benchmark::DoNotOptimize(measured.step(sim::from_section(fp.x)));
  }
  state.SetLabel("dopri5 (old), Richardson Jacobian");
}
BENCHMARK(BM_FixedPointOld)->Unit(benchmark::kMillisecond);

static void BM_FixedPoint(benchmark::State& state) {
  const sim::Walker w(BipedParams{}, ReferenceParams{});
  for (auto _ : state) benchmark::DoNotOptimize(analysis::find_gait(w, {-0.25, 1.1, 0.93}));
  state.SetLabel("dop853, exact Jacobian");
}
BENCHMARK(BM_FixedPoint)->Unit(benchmark::kMillisecond);

static void BM_GaitSensitivities(benchmark::State& state) {
  const sim::Walker w(BipedParams{}, ReferenceParams{});
  const analysis::GaitFixedPoint g = analysis::find_gait(w, analysis::paper_fixed_point());
  for (auto _ : state) benchmark::DoNotOptimize(analysis::gait_sensitivities(w, g));
}
BENCHMARK(BM_GaitSensitivities)->Unit(benchmark::kMicrosecond);

// The reduced right-hand side (closed-form M, h, g) and the point-mass sums it replaced.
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

static void BM_DynamicsPointMassSums(benchmark::State& state) {
  const KneedBiped model(BipedParams{});
  double a = -0.2;
  for (auto _ : state) {
    const double th[3] = {a, 0.2, 0.5}, dth[3] = {1.0, 0.9, 1.2};
    benchmark::DoNotOptimize(dynamics_t(model, th, dth));
    a += 1e-9;
  }
}
BENCHMARK(BM_DynamicsPointMassSums)->Unit(benchmark::kNanosecond);

BENCHMARK_MAIN();
