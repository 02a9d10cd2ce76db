// `kneewalk gsn`, `kneewalk mfpt`, `kneewalk mfpt-merge`: the gait on rough ground —
// its gait sensitivity norm, and its mean first-passage time on i.i.d. normal terrain.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "cli/basin_options.hpp"
#include "cli/commands.hpp"
#include "cli/mfpt_options.hpp"
#include "cli/options.hpp"
#include "study/basin.hpp"
#include "compute/terminal_progress.hpp"
#include "study/gsn.hpp"
#include "study/mfpt.hpp"

namespace kneewalk::cli {

namespace {

struct GsnArgs {
  ModelOptions model;
  double sigma = 0.0;  // > 0: also the variance check over `walks` walks of `steps` steps
  int walks = 50, steps = 2000;
  int threads = 0;
  std::uint64_t seed = 1;
  bool json = false;
  std::string out;
};

void print_gsn(std::FILE* f, const GsnArgs& a, const analysis::GaitSensitivityNorm& n, const nlohmann::json& j);

void run_gsn(const GsnArgs& a) {
  check_out(a.out, Output::Result, a.json);
  study::gsn::Config c;
  c.model = a.model;
  if (a.sigma > 0.0) c.check = {.sigma = a.sigma, .walks = a.walks, .steps = a.steps, .seed = a.seed};
  c.threads = a.threads;
  const study::gsn::Result r = study::gsn::run(c);
  const nlohmann::json j = study::gsn::sidecar(r);
  if (a.json) {
    emit(a.out, j.dump(2) + "\n");
    return;
  }
  emit(a.out, printed([&](std::FILE* f) { print_gsn(f, a, r.gait.gsn, j); }));
}

void print_gsn(std::FILE* f, const GsnArgs& a, const analysis::GaitSensitivityNorm& n, const nlohmann::json& j) {
  std::fprintf(f, "gait sensitivity norm (H2, indicators T [s], L [m], v [m/s]):\n");
  std::fprintf(f, "  ground height h [per m]:   %.5g  (T %.5g, L %.5g, v %.5g)\n", n.norm[0], n.gain(0, 0),
               n.gain(1, 0), n.gain(2, 0));
  std::fprintf(f, "  hip kick v [per m/s]:      %.5g  (T %.5g, L %.5g, v %.5g)\n", n.norm[1], n.gain(0, 1),
               n.gain(1, 1), n.gain(2, 1));
  if (j.contains("variance_check")) {
    const auto& c = j["variance_check"];
    std::fprintf(f, "variance check, sigma = %g m, %d walks of %d steps: simulated / predicted =", a.sigma, a.walks,
                 a.steps);
    for (int i = 0; i < 3; ++i)
      std::fprintf(f, " %.4f (se %.4f)", c["ratio_simulated_to_predicted"][i].get<double>(),
                   c["ratio_simulated_to_predicted_se"][i].get<double>());
    std::fprintf(f, "; simulated / same heights linearised =");
    for (double r : c["ratio_simulated_to_linear_walk"]) std::fprintf(f, " %.4f", r);
    std::fprintf(f, "\n");
  }
}

void run_mfpt(MfptArgs a) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!a.shard.empty()) {
    a.config.shard = study::basin::parse_shard(a.shard);
    if (a.out.empty() || is_stdout(a.out))
      throw std::invalid_argument("--shard needs -o/--out FILE.csv (the part file to merge later)");
  }
  check_out(a.out, Output::Dataset);
  if (a.json && is_stdout(a.out))
    throw CLI::ValidationError("--json and --out " + a.out + " would both write standard output");
  const study::mfpt::Result r = study::mfpt::run(a.config, a.quiet ? study::Progress{} : figures::terminal_progress());
  report_mfpt(a, r, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

struct MergeArgs {
  std::vector<std::string> parts;
  std::string out;
  bool json = false;
};

void run_merge(const MergeArgs& a) {
  require_out(a.out);
  check_out(a.out, Output::Dataset);
  if (a.json && is_stdout(a.out))
    throw CLI::ValidationError("--json and --out " + a.out + " would both write standard output");
  const study::mfpt::Merged m = study::mfpt::merge(a.parts);
  if (!is_stdout(a.out)) ensure_parent(a.out);
  io::write_dataset(a.out, study::mfpt::to_dataset(m), study::mfpt::sidecar(m));
  const auto& e = m.estimate;
  if (a.json) {
    nlohmann::json j = study::mfpt::estimate_json(e);
    j["parts"] = a.parts.size();
    io::write_stdout(j.dump(2) + "\n");
    return;
  }
  std::fprintf(summary_stream(a.out), "merged %zu parts, %zu walks, into %s: MFPT = %.4g steps, 95 %% [%.4g, %.4g]\n",
               a.parts.size(), e.walks, is_stdout(a.out) ? "standard output" : a.out.c_str(), e.mfpt, e.lo, e.hi);
}

}  // namespace

void register_terrain(CLI::App& app) {
  auto g = std::make_shared<GsnArgs>();
  CLI::App* gsn = app.add_subcommand("gsn", "gait sensitivity norm of the gait to ground height and a hip kick");
  add_model_options(*gsn, g->model);
  gsn->add_option("--check-sigma", g->sigma, "also walk on N(0, sigma^2) ground and compare variances [m]")
      ->check(in(ValueDomain::between(0.0, 0.05)));
  gsn->add_option("--check-walks", g->walks, "walks of the variance check (walk i: terrain walk i of --seed)")
      ->check(in(ValueDomain::count(2, 1e6)))
      ->capture_default_str()
      ->needs("--check-sigma");
  gsn->add_option("--check-steps", g->steps, "steps of each walk of the variance check")
      ->check(in(ValueDomain::count(10, 1e7)))
      ->capture_default_str()
      ->needs("--check-sigma");
  add_stale_alias(*gsn, "--walks", "--check-walks", g->walks)
      ->check(in(ValueDomain::count(2, 1e6)))
      ->needs("--check-sigma");
  add_stale_alias(*gsn, "--steps", "--check-steps", g->steps)
      ->check(in(ValueDomain::count(10, 1e7)))
      ->needs("--check-sigma");
  add_jobs(*gsn, g->threads);
  add_seed(*gsn, g->seed)->needs("--check-sigma");  // only the variance check walks on terrain
  add_json(*gsn, g->json);
  add_out(*gsn, g->out, Output::Result);
  gsn->callback([g] { run_gsn(*g); });

  auto m = std::make_shared<MfptArgs>();
  CLI::App* mfpt = app.add_subcommand("mfpt", "mean first-passage time on i.i.d. normal terrain (Monte Carlo)");
  add_mfpt_options(*mfpt, *m, /*with_shard=*/true);
  mfpt->callback([m] { run_mfpt(*m); });

  auto mg = std::make_shared<MergeArgs>();
  CLI::App* merge = app.add_subcommand("mfpt-merge", "reassemble `mfpt --shard I/N` parts into one run");
  merge->add_option("parts", mg->parts, "the part datasets (CSV with .json sidecars)")->required();
  add_dataset_out(*merge, mg->out);
  add_json(*merge, mg->json);
  merge->callback([mg] { run_merge(*mg); });
}

}  // namespace kneewalk::cli
