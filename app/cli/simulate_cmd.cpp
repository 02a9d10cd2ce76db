// `kneewalk simulate`: a trajectory sampled at a fixed rate on the dense output, as a dataset.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "study/trajectory.hpp"

namespace kneewalk::cli {

namespace {

struct SimulateArgs {
  study::trajectory::Config config;
  std::string init;
  std::string out;
  DfcOptions dfc;
};

void run(SimulateArgs a) {
  require_out(a.out);
  check_out(a.out, Output::Dataset);
  const double worst = study::trajectory::worst_rows(a.config);
  if (worst > study::trajectory::kMaxRows)
    throw CLI::ValidationError("--steps " + std::to_string(a.config.steps) + " at --rate " +
                               format_number(a.config.rate) + " may write up to " + format_number(worst) +
                               " rows, over the limit of " + format_number(study::trajectory::kMaxRows));
  if (!a.init.empty()) a.config.init = parse_triple(a.init, "--init");
  a.config.control = a.dfc.control();
  try {
    study::trajectory::write(a.config, a.out);
  } catch (const study::trajectory::WalkEnded& e) {
    throw std::runtime_error(std::string(e.what()) +
                             (is_stdout(a.out) ? "; standard output incomplete" : "; " + a.out + " not written"));
  }
}

}  // namespace

void register_simulate(CLI::App& app) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand("simulate", "simulate N steps and write a sampled trajectory (a dataset)");
  add_model_options(*cmd, a->config.model);
  cmd->add_option("--steps", a->config.steps, help::kSteps)
      ->check(in(ValueDomain::count(1, 1e6)))
      ->capture_default_str();
  cmd->add_option("--rate", a->config.rate, "samples per second")
      ->check(in({.lo = 0.0, .hi = 1e6, .lo_open = true}))
      ->capture_default_str();
  cmd->add_option("--init", a->init, help::kInit);
  cmd->add_option("--terrain-sigma", a->config.terrain_sigma,
                  "rough ground: step k lands h_k ~ N(0, S^2) above its stance level [m]")
      ->check(in(ValueDomain::between(0.0, 0.2)));
  add_seed(*cmd, a->config.seed)->needs("--terrain-sigma");  // the terrain's heights, nothing else
  add_dfc_options(*cmd, a->dfc);
  add_dataset_out(*cmd, a->out);
  cmd->callback([a] { run(*a); });
}

}  // namespace kneewalk::cli
