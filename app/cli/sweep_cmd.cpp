// `kneewalk sweep`: a parameter study along A_m, δ or a2 for a list of foot radii (Figs. 12–14).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "study/sweep.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "compute/terminal_progress.hpp"
#include "io/dataset.hpp"

namespace kneewalk::cli {

namespace {

std::string joined(const std::vector<double>& values) {
  std::string s;
  for (double v : values) s += (s.empty() ? "" : ",") + format_number(v);
  return s;
}

struct SweepArgs {
  ModelOptions model;
  std::string param;
  double from = NAN, to = NAN, step = study::sweep::Config{}.step;
  std::string radii = joined(study::sweep::Config{}.radii);
  int threads = 0;
  int max_steps = analysis::ContinuationOptions{}.max_steps;
  bool no_fixed_points = false;
  std::string out;
  bool quiet = false, json = false;
  DfcOptions dfc;
};

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw CLI::ValidationError(option, "expected comma-separated numbers, got '" + text + "'");
    out.push_back(v);
  }
  if (out.empty()) throw CLI::ValidationError(option, "expected at least one number");
  return out;
}

void run(const SweepArgs& a) {
  const auto param = analysis::parse_sweep_param(a.param);
  if (!param) throw CLI::ValidationError("--param", "unknown parameter '" + a.param + "' (expected Am, delta or a2)");
  if (!std::isfinite(a.step) || !(a.step > 0.0)) throw CLI::ValidationError("--step", "must be positive");
  if (!(a.to >= a.from))
    throw CLI::ValidationError("--to " + format_number(a.to) + " is below --from " + format_number(a.from));
  study::sweep::Config spec;
  spec.param = *param;
  spec.from = a.from;
  spec.to = a.to;
  spec.step = a.step;
  spec.radii = parse_list(a.radii, "--foot-radii");
  spec.base = a.model.params;
  spec.ref = a.model.ref;
  spec.continuation.scuffing = a.model.scuffing;
  spec.continuation.max_steps = a.max_steps;
  spec.continuation.fixed_points = !a.no_fixed_points;
  spec.continuation.control = a.dfc.control();
  spec.threads = a.threads;
  check_out(a.out, Output::Dataset);
  if (a.json && is_stdout(a.out))
    throw CLI::ValidationError("--json and --out " + a.out + " would both write standard output");
  const study::sweep::Result r = study::sweep::run(spec, a.quiet ? study::Progress{} : figures::terminal_progress());
  const nlohmann::json sidecar = study::sweep::sidecar(r);
  if (!a.out.empty()) io::write_dataset(a.out, study::sweep::to_dataset(r), sidecar);
  if (a.json) {
    const nlohmann::json j{{"param", a.param}, {"summary", sidecar.at("summary")}};
    return io::write_stdout(j.dump(2) + "\n");
  }
  std::FILE* f = summary_stream(a.out);
  for (const auto& s : r.summary) {
    if (!s.any) {
      std::fprintf(f, "R = %.3f: no convergent walking at the start value\n", s.R);
      continue;
    }
    std::fprintf(
        f, "R = %.3f: convergent %g .. %g (below: %s at %g; above: %s at %g); least specific resistance %.5f at %g",
        s.R, s.lower.last, s.upper.last, s.lower.why.c_str(), s.lower.first_bad, s.upper.why.c_str(), s.upper.first_bad,
        s.optimum_mu, s.optimum);
    for (double x : s.period_doublings) std::fprintf(f, "; multiplier crosses -1 at %.4f", x);
    if (s.first_period2) std::fprintf(f, "; period-2 from %g", *s.first_period2);
    std::fprintf(f, "\n");
  }
}

}  // namespace

void register_sweep(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd =
      app.add_subcommand("sweep", "parameter study along Am, delta or a2 for several foot radii (Figs. 12-14)");
  add_model_options(*cmd, a->model);
  // --foot-radii here is a list of radii; the model's single --foot-radius is replaced (and
  // the paper's symbol --R names the list).
  cmd->remove_option(cmd->get_option("--foot-radius"));
  cmd->add_option("--param", a->param, "swept parameter: Am, delta or a2")->required();
  cmd->add_option("--from", a->from, "first value")->required()->check(in({}));
  cmd->add_option("--to", a->to, "last value")->required()->check(in({}));
  cmd->add_option("--step", a->step, "grid step")->capture_default_str()->check(in(ValueDomain::positive()));
  cmd->add_option("--foot-radii,--R", a->radii, "foot radii, comma-separated [m]")->capture_default_str();
  add_jobs(*cmd, a->threads);
  cmd->add_option("--max-steps", a->max_steps, help::kMaxSteps)
      ->check(in(ValueDomain::count(1, 1e6)))
      ->capture_default_str();
  add_dfc_options(*cmd, a->dfc);
  cmd->add_flag("--no-fixed-points", a->no_fixed_points, "skip the period-1 fixed points and multipliers");
  add_dataset_out(*cmd, a->out);
  add_quiet(*cmd, a->quiet);
  add_json(*cmd, a->json);
  cmd->callback([a] { run(*a); });
}

}  // namespace kneewalk::cli
