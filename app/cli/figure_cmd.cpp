// `kneewalk figure-data` and `kneewalk figure-render`: the two stages of the figure pipeline.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "pipeline/figure_registry.hpp"
#include "report/report.hpp"
#include "io/atomic_file.hpp"

namespace kneewalk::cli {

namespace {

struct FigureArgs {
  std::string id, spec, out, data;
  int threads = 0;
  double dpi = 0;
};

figures::Spec load_spec(const FigureArgs& a) {
  const std::string path = a.spec.empty() ? "paper/figures/" + a.id + ".toml" : a.spec;
  figures::Spec s = figures::Spec::load(path);
  if (s.id() != a.id) throw std::runtime_error(path + ": id is '" + s.id() + "', expected '" + a.id + "'");
  return s;
}

// Wall time of a pipeline stage, for the report's provenance, written beside that stage's
// outputs (never into its inputs): <data_dir>/<id>.timing.json, <out_base>.timing.json.
void record_time(const std::string& path, const char* key, double seconds) {
  io::write_file_atomic(path, nlohmann::json{{key, seconds}}.dump() + "\n");
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void register_figure(CLI::App& app) {
  auto a = std::make_shared<FigureArgs>();
  CLI::App* data = app.add_subcommand("figure-data", "compute a figure's datasets from its spec");
  data->add_option("id", a->id, "figure id, e.g. fig10")->required();
  data->add_option("--spec", a->spec, "spec file (default paper/figures/<id>.toml)");
  data->add_option("--out", a->out, "data directory")->required();
  data->add_option("-j,--threads", a->threads, "threads (default $KNEEWALK_THREADS or all cores)")
      ->check(in(Range::count(0, 1024)));
  data->callback([a] {
    const figures::Spec spec = load_spec(*a);
    std::filesystem::create_directories(a->out);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      pipeline::figure_stages(a->id).data(spec, a->out, {a->threads});
    } catch (const ParameterError& e) {  // a value the spec implies (e.g. a basin grid too large)
      throw std::runtime_error(spec.path() + ": " + e.what());
    }
    record_time(a->out + "/" + a->id + ".timing.json", "data_s", seconds_since(t0));
  });

  auto r = std::make_shared<FigureArgs>();
  CLI::App* render = app.add_subcommand("figure-render", "render a figure from its datasets (PNG, PDF, SVG)");
  render->add_option("id", r->id, "figure id, e.g. fig10")->required();
  render->add_option("--spec", r->spec, "spec file (default paper/figures/<id>.toml)");
  render->add_option("--data", r->data, "data directory")->required();
  render->add_option("--out", r->out, "output path without extension, e.g. figures/fig10")->required();
  render->add_option("--dpi", r->dpi, "PNG resolution, overriding the spec")->check(in({.lo = 0.0, .hi = 2400.0, .lo_open = true}));
  render->callback([r] {
    const figures::Spec spec = load_spec(*r);
    figures::set_dpi_override(r->dpi);
    const auto t0 = std::chrono::steady_clock::now();
    pipeline::figure_stages(r->id).render(spec, r->data, r->out);
    if (r->dpi == 0) record_time(r->out + ".timing.json", "render_s", seconds_since(t0));
  });

  auto rep = std::make_shared<figures::ReportInputs>();
  auto check = std::make_shared<bool>(false);
  CLI::App* report = app.add_subcommand("report", "write figures/index.html and REPORT.md: the paper's claims beside ours");
  report->add_option("--claims", rep->claims, "claims file")->capture_default_str();
  report->add_option("--specs", rep->specs_dir, "figure specs directory")->capture_default_str();
  report->add_option("--data", rep->data_dir, "data directory")->capture_default_str();
  report->add_option("--out", rep->out_dir, "output directory (figures beside the page)")->capture_default_str();
  report->add_flag("--check", *check, "exit non-zero on a missing figure, a regressed or unexplained claim");
  report->callback([rep, check] {
    const figures::ReportSummary s = figures::write_report(*rep);
    std::cout << "claims: " << s.totals() << "\n";
    const auto problems = s.problems();
    for (const auto& p : problems) std::cerr << "kneewalk: report: " << p << "\n";
    if (*check && !problems.empty()) throw std::runtime_error("report check failed: " + std::to_string(problems.size()) + " problem(s)");
  });
}

}  // namespace kneewalk::cli
