// `kneewalk simulate`: a trajectory sampled at a fixed rate on the dense output, as CSV.
#include <iostream>
#include <memory>

#include "analysis/gait.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "io/atomic_file.hpp"

namespace kneewalk::cli {

namespace {

struct SimulateArgs {
  ModelOptions model;
  int steps = 10;
  double rate = 100.0;
  std::string init;
  std::string csv;
};

// Rows a trajectory file may hold (about 2.5 GB of CSV). Refused before any work.
constexpr double kMaxRows = 1e7;

void run(const SimulateArgs& a) {
  // Each step may last up to the walker's time limit, so that bounds the rows.
  const double worst = a.steps * a.model.sim().max_step_time * a.rate;
  if (worst > kMaxRows)
    throw CLI::ValidationError("--steps " + std::to_string(a.steps) + " at --rate " + format_number(a.rate) +
                               " may write up to " + format_number(worst) + " rows, over the limit of " +
                               format_number(kMaxRows));
  const sim::Walker w(a.model.params, a.model.ref, a.model.sim());
  const Vec3 init = a.init.empty() ? analysis::paper_fixed_point() : parse_triple(a.init, "--init");
  io::AtomicFile file(a.csv);
  std::ostream& out = file.stream();
  out << "t,step,phase,theta1,theta2,theta3,dtheta1,dtheta2,dtheta3,energy,torque,clearance,"
         "knee_angle,hip_x,hip_z,hip_swing_com\n";
  const KneedBiped& model = w.model();
  sim::Sampler sampler;
  sampler.dt = 1.0 / a.rate;
  sampler.emit = [&](const sim::Sample& s) {
    const Kinematics k = kinematics(model, s.state.th, s.x_foot);
    out << s.t << ',' << s.step << ',' << s.phase;
    for (int i = 0; i < 3; ++i) out << ',' << s.state.th[i];
    for (int i = 0; i < 3; ++i) out << ',' << s.state.dth[i];
    out << ',' << s.energy << ',' << s.torque << ',' << s.clearance << ','
        << s.state.th[2] - s.state.th[1] << ',' << k.hip.x << ',' << k.hip.z << ','
        << hip_to_swing_com(model, s.state.th) << '\n';
  };
  const sim::WalkResult r = sim::walk(w, sim::from_section(init), a.steps, &sampler);
  if (r.outcome != sim::Outcome::Walked)
    throw std::runtime_error("the walk ended at step " + std::to_string(r.steps.size()) + ": " +
                             std::string(sim::to_string(r.outcome)) + "; " + a.csv + " not written");
  file.commit();
}

}  // namespace

void register_simulate(CLI::App& app) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand("simulate", "simulate N steps and write a sampled trajectory");
  add_model_options(*cmd, a->model);
  cmd->add_option("--steps", a->steps, "number of steps")->check(in(Range::count(1, 1e6)))->capture_default_str();
  cmd->add_option("--rate", a->rate, "samples per second")->check(in({.lo = 0.0, .hi = 1e6, .lo_open = true}))->capture_default_str();
  cmd->add_option("--init", a->init, "post-impact start th1,dth1,dth2 (default: the paper's fixed point)");
  cmd->add_option("--csv", a->csv, "output CSV file")->required();
  cmd->callback([a] { run(*a); });
}

}  // namespace kneewalk::cli
