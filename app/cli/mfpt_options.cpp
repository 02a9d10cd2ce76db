#include "cli/mfpt_options.hpp"

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/basin_options.hpp"
#include "cli/options.hpp"

namespace kneewalk::cli {

void add_mfpt_options(CLI::App& app, MfptArgs& a, bool with_shard) {
  add_model_options(app, a.config.model);
  app.add_option("--sigma", a.config.sigma, "terrain height standard deviation [m]")
      ->check(in({.lo = 0.0, .hi = 0.2, .lo_open = true}))
      ->required();
  app.add_option("--walks", a.config.walks, "walks")->check(in(ValueDomain::count(1, 1e9)))->capture_default_str();
  app.add_option("--cap", a.config.cap, "steps after which a walk counts as censored")
      ->check(in(ValueDomain::count(1, 1e9)))
      ->capture_default_str();
  add_seed(app, a.config.seed);
  if (with_shard) app.add_option("--shard", a.shard, help::kShard);
  add_jobs(app, a.config.threads);
  add_dataset_out(app, a.out);
  add_quiet(app, a.quiet);
  add_json(app, a.json);
}

void report_mfpt(const MfptArgs& a, const study::mfpt::Result& r, double secs) {
  if (!a.out.empty()) {
    if (!is_stdout(a.out)) ensure_parent(a.out);
    io::write_dataset(a.out, study::mfpt::to_dataset(r), study::mfpt::sidecar(r));
    record_run_time(a.out, secs);
  }
  const auto& e = r.estimate;
  if (a.json) {
    nlohmann::json j = study::mfpt::estimate_json(e);
    j["sigma"] = a.config.sigma;
    j["cap"] = a.config.cap;
    io::write_stdout(j.dump(2) + "\n");
    return;
  }
  std::fprintf(
      summary_stream(a.out),
      "sigma = %g m: %zu walks (cap %d steps, %zu capped), %zu falls; MFPT = %.4g steps, 95 %% [%.4g, %.4g]; %.1f s\n",
      a.config.sigma, e.walks, a.config.cap, e.capped, e.falls, e.mfpt, e.lo, e.hi, secs);
}

}  // namespace kneewalk::cli
