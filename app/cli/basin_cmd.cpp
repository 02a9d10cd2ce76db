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
#include "figures/terminal_progress.hpp"

namespace kneewalk::cli {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run_basin(const BasinArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const study::basin::Config c = basin_config(a);
  std::optional<analysis::Shard> shard;
  if (!a.shard.empty()) {
    shard = c.shard;
    if (a.out.empty() || is_stdout(a.out))
      throw std::invalid_argument("--shard needs -o/--out FILE.csv (the part file to merge later)");
  }
  const study::basin::Result r = study::basin::run(c, a.quiet ? study::Progress{} : figures::terminal_progress());
  report_basin(a, c.setup, r.model, r.grids, r.data, shard, seconds_since(t0));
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
  analysis::check_ball_options(a.ball);  // before the fixed point: a bad march fails at once
  check_out(a.out, Output::Dataset);
  if (a.json && is_stdout(a.out))
    throw CLI::ValidationError("--json and --out " + a.out + " would both write standard output");
  const auto t0 = std::chrono::steady_clock::now();
  const analysis::BasinSetup s = basin_setup(a.basin);
  const analysis::BasinModel m = analysis::make_basin_model(s);
  const analysis::BallResult r = study::basin::ball(m, a.ball, a.basin.threads,
                                                          a.basin.quiet ? study::Progress{} : figures::terminal_progress());
  const double secs = seconds_since(t0);
  constexpr double kPaper = 0.0538;
  nlohmann::json slices = nlohmann::json::object();
  if (!a.slices.empty()) {
    const io::Dataset d = io::read_csv(a.slices);
    for (const char* g : {"a", "b", "c"}) {
      const double sr = study::basin::slice_ball_radius(d, m.classifier.metric(), g);
      if (std::isfinite(sr)) slices[g] = sr;
    }
  }
  if (!a.out.empty()) {
    if (!is_stdout(a.out)) ensure_parent(a.out);
    io::Dataset d({"direction", "u_theta1", "u_dtheta1", "u_dtheta2", "exit", "exit_class"});
    for (std::size_t k = 0; k < r.directions.size(); ++k) {
      const auto& b = r.directions[k];
      d.add_row({std::to_string(k), io::number(b.direction[0]), io::number(b.direction[1]), io::number(b.direction[2]),
                 io::number(b.exit), std::string(analysis::to_string(b.exit_class))});
    }
    nlohmann::json meta = study::basin::meta(s, m, {});
    meta.erase("grids");
    meta["ball"] = {{"directions", a.ball.directions}, {"march", a.ball.march},
                    {"max_radius", a.ball.max_radius}, {"tolerance", a.ball.tolerance}, {"radius", r.radius}};
    io::write_dataset(a.out, d, meta);
  }
  const Vec3 worst = m.classifier.metric().along(r.worst_direction, r.radius);
  if (a.json) {
    nlohmann::json j{{"radius", r.radius},
                     {"paper", kPaper},
                     {"directions", a.ball.directions},
                     {"worst_direction", {r.worst_direction[0], r.worst_direction[1], r.worst_direction[2]}},
                     {"worst_point", {worst[0], worst[1], worst[2]}},
                     {"exit_class", analysis::to_string(r.worst_class)},
                     {"slice_radii", slices},
                     {"seconds", secs}};
    io::write_stdout(j.dump(2) + "\n");
    return;
  }
  std::FILE* f = summary_stream(a.out);
  std::fprintf(f, "ball radius %.2f %% (paper: 5.38 %%), relative metric sqrt(sum(((x_i - x*_i)/|x*_i|)^2)) "
               "over (theta1, dtheta1, dtheta2)\n", 100.0 * r.radius);
  std::fprintf(f, "  %d directions (Fibonacci sphere), march %.2f %%, bisection to %.3f %%, %.1f s\n",
               a.ball.directions, 100.0 * a.ball.march, 100.0 * a.ball.tolerance, secs);
  std::fprintf(f, "  nearest exit at (theta1, dtheta1, dtheta2) = (%.4f, %.4f, %.4f): %s\n", worst[0], worst[1],
               worst[2], std::string(analysis::to_string(r.worst_class)).c_str());
  for (const auto& [g, v] : slices.items())
    std::fprintf(f, "  slice %s: nearest non-member grid point at %.2f %%\n", g.c_str(), 100.0 * v.get<double>());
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
      "basin-ball", "largest ball around the fixed point inside the basin (paper: 5.38 %, with --scuffing ignored as Section 6.3)");
  add_model_options(*ball, b->basin.model);
  ball->add_option("--directions", b->ball.directions, "directions on a Fibonacci sphere")
      ->check(in(Range::count(1, 1e6)))
      ->capture_default_str();
  ball->add_option("--march", b->ball.march, "outward march step (relative)")->check(in({.lo = 0.0, .hi = 1.0, .lo_open = true}))->capture_default_str();
  ball->add_option("--max-radius", b->ball.max_radius, "largest radius tried (relative)")
      ->check(in({.lo = 0.0, .hi = 10.0, .lo_open = true}))
      ->capture_default_str();
  ball->add_option("--tolerance", b->ball.tolerance, "bisection tolerance (relative)")
      ->check(in({.lo = 0.0, .hi = 1.0, .lo_open = true}))
      ->capture_default_str();
  ball->add_option("--slices", b->slices, "a basin dataset (e.g. figures/data/fig15.csv; '-': standard input) to verify the radius on");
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
