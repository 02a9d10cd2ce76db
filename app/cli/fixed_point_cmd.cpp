// `kneewalk fixed-point`: the period-1 gait, its multipliers and descriptors.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "study/gait.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"

namespace kneewalk::cli {

namespace {

struct FixedPointArgs {
  study::gait::Config config;
  std::string guess;
  bool json = false;
  std::string out;
  DfcOptions dfc;
};

void print(std::FILE* f, const FixedPointArgs& a, const study::gait::Result& r);

void run(FixedPointArgs a) {
  if (!a.guess.empty()) a.config.guess = parse_triple(a.guess, "--guess");
  a.config.control = a.dfc.control();
  const study::gait::Result r = study::gait::run(a.config);
  if (a.json) return emit(a.out, study::gait::sidecar(r).dump(2) + "\n");
  emit(a.out, printed([&](std::FILE* f) { print(f, a, r); }));
}

void print(std::FILE* f, const FixedPointArgs& a, const study::gait::Result& r) {
  const analysis::GaitFixedPoint& g = r.gait;
  const analysis::GaitDescriptors& d = r.descriptors;
  const auto& sens = r.sensitivities;
  const sim::JointState s = sim::from_section(g.fp.x);
  std::vector<double> moduli;
  for (auto m : g.fp.multipliers) moduli.push_back(std::abs(m));
  std::fprintf(f, "fixed point [th1 th2 th3 dth1 dth2 dth3] = [%.4f %.4f %.4f %.4f %.4f %.4f]\n", s.th[0], s.th[1],
               s.th[2], s.dth[0], s.dth[1], s.dth[2]);
  std::fprintf(f, "|multipliers| =");
  for (double m : moduli) std::fprintf(f, " %.4f", m);
  std::fprintf(f, "  (%s)\n", g.fp.stable() ? "stable" : "unstable");
  if (a.config.control) {
    // The control vanishes on the period-1 orbit: the same fixed point, other multipliers.
    std::fprintf(f, "with delayed feedback Am_k = Am + %g (%s_k - %s_k-1): |multipliers| =", a.config.control->gain,
                 std::string(analysis::dfc::to_string(a.config.control->state)).c_str(),
                 std::string(analysis::dfc::to_string(a.config.control->state)).c_str());
    for (auto m : r.controlled_multipliers) std::fprintf(f, " %.4f", std::abs(m));
    std::fprintf(f, "  (%s)\n", std::abs(r.controlled_multipliers[0]) < 1.0 ? "stable" : "unstable");
  }
  std::fprintf(f, "step period T = %.4f s, step length = %.4f m, speed = %.4f m/s\n", d.step_period, d.step_length,
               d.speed);
  std::fprintf(f, "specific resistance = %.5f, mid-swing clearance = %.4f m%s\n", d.specific_resistance, d.clearance,
               d.scuffed ? " (scuffs)" : "");
  if (!sens) return;
  std::fprintf(f, "sensitivities d/d(Am [rad], Tset [s], delta [s]):\n");
  auto row = [f](const char* name, const Eigen::RowVector3d& r) {
    std::fprintf(f, "  %-20s % .6g % .6g % .6g\n", name, r[0], r[1], r[2]);
  };
  row("th1*", sens->fixed_point.row(0));
  row("dth1*", sens->fixed_point.row(1));
  row("dth2*", sens->fixed_point.row(2));
  row("step period", sens->step_period);
  row("step length", sens->step_length);
  row("speed", sens->speed);
  row("specific resistance", sens->specific_resistance);
  row("clearance", sens->clearance);
}

}  // namespace

void register_fixed_point(CLI::App& app) {
  auto a = std::make_shared<FixedPointArgs>();
  CLI::App* cmd = app.add_subcommand("fixed-point", "find the period-1 gait and its multipliers");
  add_model_options(*cmd, a->config.model);
  cmd->add_option("--guess", a->guess, "initial guess th1,dth1,dth2 (default: the paper's fixed point)");
  cmd->add_option("--settle", a->config.settle, "steps to walk before retrying Newton when it fails")
      ->check(in(ValueDomain::count(0, 1e6)));
  add_json(*cmd, a->json);
  add_out(*cmd, a->out, Output::Result);
  add_dfc_options(*cmd, a->dfc);
  cmd->add_flag("--sensitivities", a->config.sensitivities,
                "also the derivatives of the fixed point and of T, step length, speed, specific resistance and "
                "clearance with respect to Am, Tset, delta (implicit-function theorem)");
  cmd->callback([a] {
    check_out(a->out, Output::Result, a->json);
    run(*a);
  });
}

}  // namespace kneewalk::cli
