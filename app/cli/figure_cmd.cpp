// `kneewalk figure-data` (the compute stage of the figure pipeline) and `kneewalk report`.
// The render stage is `figure-render`, in kneewalk-draw (figure_render_cmd.cpp).
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/figure_spec.hpp"
#include "cli/options.hpp"
#include "cli/paths.hpp"
#include "compute/terminal_progress.hpp"
#include "pipeline/data_stages.hpp"
#include "report/report.hpp"

namespace kneewalk::cli {

namespace {

// The report's counts, by kind and verdict, with what --check fails on.
nlohmann::json report_json(const figures::ReportSummary& s) {
  using figures::ClaimKind, figures::Verdict;
  auto counts = [&](ClaimKind k) {
    return nlohmann::json{{"reproduced", s.count(Verdict::Reproduced, k)},
                          {"differs_explained", s.count(Verdict::DiffersExplained, k)},
                          {"not_reproduced", s.count(Verdict::NotReproduced, k)},
                          {"not_computed", s.count(Verdict::NotComputed, k)},
                          {"total", s.total(k)}};
  };
  nlohmann::json extras{{"hold", 0}, {"fail", 0}, {"not_computed", 0}, {"total", s.extras.size()}};
  for (const auto& r : s.extras) {  // the extras hold or fail: the words of extras_totals()
    const char* key = r.verdict == Verdict::Reproduced    ? "hold"
                      : r.verdict == Verdict::NotComputed ? "not_computed"
                                                          : "fail";
    extras[key] = extras[key].get<int>() + 1;
  }
  return {{"reproductions", counts(ClaimKind::Reproduction)},
          {"consistency", counts(ClaimKind::Consistency)},
          {"extras", extras},
          {"missing_figures", s.missing_figures},
          {"missing_extras", s.missing_extras},
          {"problems", s.problems()}};
}

struct DataArgs {
  std::string id, spec, out;
  int threads = 0;
  bool ci = false, quiet = false;
};

}  // namespace

void register_figure(CLI::App& app) {
  auto a = std::make_shared<DataArgs>();
  CLI::App* data = app.add_subcommand(
      "figure-data",
      "compute a figure's datasets from its spec (default: the project's paper/specs/<id>.toml, else "
      "paper/extra/<id>.toml) into -o (default: the project's figures/data; ./figures/data once installed)");
  data->add_option("id", a->id, "figure id, e.g. fig10")->required();
  data->add_option("--spec", a->spec, help::kSpec);
  a->out = figures_dir() + "/data";
  add_out(*data, a->out, Output::Directory);
  add_jobs(*data, a->threads);
  add_quiet(*data, a->quiet);
  data->add_flag("--ci", a->ci, help::kCi);
  data->callback([a] {
    check_out(a->out, Output::Directory);
    const figures::Spec spec = load_figure_spec(a->id, a->spec, a->ci);
    std::filesystem::create_directories(a->out);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      pipeline::data_stage(a->id)(
          spec, a->out,
          {.threads = a->threads, .progress = a->quiet ? study::Progress{} : figures::terminal_progress()});
    } catch (const ParameterError& e) {  // a value the spec implies (e.g. a basin grid too large)
      throw std::runtime_error(spec.path() + ": " + e.what());
    }
    record_time(a->out + "/" + a->id + ".timing.json", "data_s", t0, spec);
  });

  auto rep = std::make_shared<figures::ReportInputs>();
  // The project's claims and specs, found from any working directory; the page goes to the
  // project's figures/ (./figures once installed) unless -o says otherwise.
  rep->claims = project_file(rep->claims);
  rep->specs_dir = project_file(rep->specs_dir);
  rep->extra_specs_dir = project_file(rep->extra_specs_dir);
  rep->extra_claims_dir = project_file(rep->extra_claims_dir);
  rep->source_root = project_file(rep->source_root);
  rep->out_dir = figures_dir();
  rep->data_dir = rep->out_dir + "/data";
  auto check = std::make_shared<bool>(false);
  auto json = std::make_shared<bool>(false);
  CLI::App* report = app.add_subcommand(
      "report",
      "write index.html and REPORT.md, the paper's claims beside ours, into -o (default: the project's "
      "figures/; ./figures once installed) from the datasets in --data (default: the same figures/data)");
  report->add_option("--claims", rep->claims, "claims file (default: the project's paper/claims.toml)");
  report->add_option("--specs", rep->specs_dir, "figure specs directory (default: the project's paper/specs)");
  report->add_option("--extra-specs", rep->extra_specs_dir,
                     "specs of the studies beyond the paper (default: the project's paper/extra)");
  report->add_option("--extra-claims", rep->extra_claims_dir,
                     "directory of their results files (default: the project's paper/extra/claims)");
  report->add_option("--data", rep->data_dir, help::kDataDir);
  add_out(*report, rep->out_dir, Output::Directory);
  report->add_flag("--check", *check, "exit non-zero on a missing figure, a regressed or unexplained claim");
  add_json(*report, *json);
  report->callback([rep, check, json] {
    check_out(rep->out_dir, Output::Directory);
    // The output folder is made when missing, and taken away again when the report fails.
    const bool made = std::filesystem::create_directories(rep->out_dir);
    figures::ReportSummary s;
    try {
      s = figures::write_report(*rep);
    } catch (...) {
      std::error_code ec;
      if (made) std::filesystem::remove(rep->out_dir, ec);  // only when still empty
      throw;
    }
    if (*json)
      io::write_stdout(report_json(s).dump(2) + "\n");
    else
      std::cout << "claims: " << s.totals() << "\n" << s.extras_totals() << "\n";
    const auto problems = s.problems();
    for (const auto& p : problems) std::cerr << "kneewalk: report: " << p << "\n";
    if (*check && !problems.empty())
      throw std::runtime_error("report check failed: " + std::to_string(problems.size()) + " problem(s)");
  });
}

}  // namespace kneewalk::cli
