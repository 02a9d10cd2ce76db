// `kneewalk basin`, `kneewalk basin-merge`, `kneewalk basin-ball`: the basin of attraction of
// Section 6.3 (Fig. 15), its shards, and the largest ball around the fixed point inside it.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "analysis/basin.hpp"
#include "cli/basin_options.hpp"
#include "cli/commands.hpp"
#include "study/basin_ball.hpp"
#include "compute/terminal_progress.hpp"

namespace kneewalk::cli {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run_basin(const BasinArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const study::basin::Config c = basin_config(a);
  if (c.shard && (a.out.empty() || is_stdout(a.out)))
    throw std::invalid_argument("--shard needs -o/--out FILE.csv (the part file to merge later)");
  const study::basin::Result r = study::basin::run(c, a.quiet ? study::Progress{} : figures::terminal_progress());
  report_basin(a, r, seconds_since(t0));
}

struct MergeArgs {
  std::vector<std::string> parts;
  std::string out;
};

void run_merge(const MergeArgs& a) {
  require_out(a.out);
  check_out(a.out, Output::Dataset);
  const study::basin::Merged merged = study::basin::merge_parts(a.parts);
  if (!is_stdout(a.out)) ensure_parent(a.out);
  io::write_dataset(a.out, merged.data, merged.meta);
  std::fprintf(summary_stream(a.out), "merged %zu parts, %zu points, into %s\n", a.parts.size(), merged.data.rows(),
               is_stdout(a.out) ? "standard output" : a.out.c_str());
}

struct BallArgs {
  BasinArgs basin;
  analysis::BallOptions ball;
  std::string slices;  // a basin dataset whose slices verify the radius
  std::string out;     // per-direction exits
  bool json = false;
};

void run_ball(const BallArgs& a) {
  analysis::check_ball_options(a.ball);  // the first refusal, as before (the study checks it again)
  check_out(a.out, Output::Dataset);
  if (a.json && is_stdout(a.out))
    throw CLI::ValidationError("--json and --out " + a.out + " would both write standard output");
  study::basin_ball::Config c{basin_setup(a.basin), a.ball, std::nullopt, a.basin.threads};
  if (!a.slices.empty()) c.slices = io::read_csv(a.slices);
  const study::basin_ball::Result r =
      study::basin_ball::run(c, a.basin.quiet ? study::Progress{} : figures::terminal_progress());
  if (!a.out.empty()) {
    if (!is_stdout(a.out)) ensure_parent(a.out);
    io::write_dataset(a.out, study::basin_ball::to_dataset(r), study::basin_ball::sidecar(r));
  }
  if (a.json) return io::write_stdout(study::basin_ball::summary(r).dump(2) + "\n");
  const Vec3 worst = r.model.classifier.metric().along(r.ball.worst_direction, r.ball.radius);
  std::FILE* f = summary_stream(a.out);
  std::fprintf(f,
               "ball radius %.2f %% (paper: 5.38 %%), relative metric sqrt(sum(((x_i - x*_i)/|x*_i|)^2)) "
               "over (theta1, dtheta1, dtheta2)\n",
               100.0 * r.ball.radius);
  std::fprintf(f, "  %d directions (Fibonacci sphere), march %.2f %%, bisection to %.3f %%, %.1f s\n",
               a.ball.directions, 100.0 * a.ball.march, 100.0 * a.ball.tolerance, r.seconds);
  std::fprintf(f, "  nearest exit at (theta1, dtheta1, dtheta2) = (%.4f, %.4f, %.4f): %s\n", worst[0], worst[1],
               worst[2], std::string(analysis::to_string(r.ball.worst_class)).c_str());
  for (const auto& [g, v] : r.slice_radii)
    std::fprintf(f, "  slice %s: nearest non-member grid point at %.2f %%\n", g.c_str(), 100.0 * v);
}

}  // namespace

void register_basin(CLI::App& app) {
  auto a = std::make_shared<BasinArgs>();
  CLI::App* cmd = app.add_subcommand(
      "basin", "basin of attraction of the Section 6.3 gait (Fig. 15, which has --scuffing ignored): slices or volume");
  add_basin_options(*cmd, *a);
  cmd->callback([a] { run_basin(*a); });

  auto mg = std::make_shared<MergeArgs>();
  CLI::App* merge = app.add_subcommand("basin-merge", "reassemble `basin --shard I/N` parts into one dataset");
  merge->add_option("parts", mg->parts, "the part datasets (CSV with .json sidecars)")->required();
  add_dataset_out(*merge, mg->out);
  merge->callback([mg] { run_merge(*mg); });

  auto b = std::make_shared<BallArgs>();
  CLI::App* ball = app.add_subcommand(
      "basin-ball",
      "largest ball around the fixed point inside the basin (paper: 5.38 %, with --scuffing ignored as Section 6.3)");
  add_model_options(*ball, b->basin.model);
  ball->add_option("--directions", b->ball.directions, "directions on a Fibonacci sphere")
      ->check(in(ValueDomain::count(1, 1e6)))
      ->capture_default_str();
  ball->add_option("--march", b->ball.march, "outward march step (relative)")
      ->check(in({.lo = 0.0, .hi = 1.0, .lo_open = true}))
      ->capture_default_str();
  ball->add_option("--max-radius", b->ball.max_radius, "largest radius tried (relative)")
      ->check(in({.lo = 0.0, .hi = 10.0, .lo_open = true}))
      ->capture_default_str();
  ball->add_option("--tolerance", b->ball.tolerance, "bisection tolerance (relative)")
      ->check(in({.lo = 0.0, .hi = 1.0, .lo_open = true}))
      ->capture_default_str();
  ball->add_option("--slices", b->slices,
                   "a basin dataset (e.g. figures/data/fig15.csv; '-': standard input) to verify the radius on");
  add_dataset_out(*ball, b->out);
  add_jobs(*ball, b->basin.threads);
  add_quiet(*ball, b->basin.quiet);
  ball->add_option("--capture-tol", b->basin.rules.capture_tol, help::kCaptureTol)
      ->check(in({.lo = 0.0, .hi = 1.0, .lo_open = true}))
      ->capture_default_str();
  add_json(*ball, b->json);
  ball->callback([b] { run_ball(*b); });
}

}  // namespace kneewalk::cli
