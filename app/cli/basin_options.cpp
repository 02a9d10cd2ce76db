#include "cli/basin_options.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <nlohmann/json.hpp>

namespace kneewalk::cli {

void add_basin_options(CLI::App& app, BasinArgs& a, bool with_shard) {
  add_model_options(app, a.model);
  app.add_option("slice", a.slice, "slice of Fig. 15: a (θ̇1×θ̇2), b (|θ1|×θ̇1), c (|θ1|×θ̇2) or all")
      ->check(CLI::IsMember({"a", "b", "c", "all"}))
      ->capture_default_str();
  app.add_flag("--volume", a.volume, "the 3-D grid θ1 ∈ [−0.4, 0] × θ̇1 ∈ [0, 3] × θ̇2 ∈ [0, 3] instead of slices");
  app.add_option("--res", a.res, "points per axis (default 101 for slices, 41 for --volume)")
      ->check(in(ValueDomain::count(2, kMaxBasinRes)));
  if (with_shard) app.add_option("--shard", a.shard, help::kShard);
  add_jobs(app, a.threads);
  add_dataset_out(app, a.out);
  add_quiet(app, a.quiet);
  add_json(app, a.json);
  app.add_option("--max-steps", a.rules.max_steps, help::kMaxSteps)
      ->check(in(ValueDomain::count(1, 1e6)))
      ->capture_default_str();
  app.add_option("--capture-tol", a.rules.capture_tol, help::kCaptureTol)
      ->check(in({.lo = 0.0, .hi = 1.0, .lo_open = true}))
      ->capture_default_str();
  app.add_option("--cycle-tol", a.rules.cycle_tol, "relative |x_n − x_(n−k)| that counts as a period-k gait (0: off)")
      ->check(in(ValueDomain::between(0.0, 1.0)))
      ->capture_default_str();
  add_dfc_options(app, a.dfc);
}

analysis::BasinSetup basin_setup(const BasinArgs& a) {
  analysis::BasinSetup s;
  s.params = a.model.params;
  s.ref = a.model.ref;
  s.sim.scuffing = a.model.scuffing;
  s.basin = a.rules;
  s.control = a.dfc.control();
  return s;
}

study::basin::Config basin_config(const BasinArgs& a) {
  check_out(a.out, Output::Dataset);
  if (a.json && is_stdout(a.out))
    throw CLI::ValidationError("--json and --out " + a.out + " would both write standard output");
  if (a.volume && a.slice != "all") throw std::invalid_argument("give either a slice or --volume, not both");
  study::basin::Config c;
  c.setup = basin_setup(a);
  c.slices = a.slice == "all" ? "abc" : a.slice;
  c.volume = a.volume;
  c.res = a.res;
  if (!a.shard.empty()) c.shard = study::basin::parse_shard(a.shard);
  c.threads = a.threads;
  return c;
}

std::vector<analysis::BasinGrid> basin_grids(const BasinArgs& a, const Vec3& fp) {
  return study::basin::grids(basin_config(a), fp);
}

void ensure_parent(const std::string& path) {
  const auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
}

void report_basin(const BasinArgs& a, const study::basin::Result& r, double seconds) {
  std::FILE* f = summary_stream(a.out);
  const io::Dataset d = study::basin::to_dataset(r);
  if (!a.out.empty()) {
    if (!is_stdout(a.out)) ensure_parent(a.out);
    io::write_dataset(a.out, d, study::basin::sidecar(r));
  }
  std::size_t total = 0;
  double steps = 0.0;
  nlohmann::json jgrids = nlohmann::json::array();
  for (const auto& g : r.grids) {
    const study::basin::Summary sum = study::basin::summarize(d, g.name);
    total += sum.points;
    steps += sum.mean_steps * sum.points;
    nlohmann::json shares = nlohmann::json::object();
    for (int k = 0; k < analysis::kBasinClassCount; ++k)
      if (sum.counts[k])
        shares[std::string(analysis::to_string(static_cast<analysis::BasinClass>(k)))] =
            static_cast<double>(sum.counts[k]) / sum.points;
    jgrids.push_back({{"name", g.name}, {"points", sum.points}, {"mean_steps", sum.mean_steps}, {"shares", shares}});
    if (a.json) continue;
    std::fprintf(f, "grid %s: %zu points, basin %.2f %%, mean %.1f steps/point\n", g.name.c_str(), sum.points,
                 100.0 * sum.share(analysis::BasinClass::Basin), sum.mean_steps);
    for (int k = 1; k < analysis::kBasinClassCount; ++k)
      if (sum.counts[k])
        std::fprintf(f, "  %-24s %6.2f %%\n",
                     std::string(analysis::to_string(static_cast<analysis::BasinClass>(k))).c_str(),
                     100.0 * sum.counts[k] / sum.points);
  }
  if (a.json) {
    const nlohmann::json j{
        {"grids", jgrids}, {"points", total}, {"steps_per_point", total ? steps / total : 0.0}, {"seconds", seconds}};
    return io::write_stdout(j.dump(2) + "\n");
  }
  std::fprintf(f, "%zu points in %.2f s (%.1f steps/point)%s%s\n", total, seconds, total ? steps / total : 0.0,
               a.out.empty() || is_stdout(a.out) ? "" : ", written to ", is_stdout(a.out) ? "" : a.out.c_str());
}

}  // namespace kneewalk::cli
