#include "study/optimize.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "analysis/parallel.hpp"
#include "model/double_pendulum.hpp"
#include "study/field_error.hpp"
#include "study/params_json.hpp"

namespace kneewalk::study::optimize {

namespace {

analysis::Problem problem(const Config& c, const ReferenceParams& start) {
  analysis::Problem p;
  p.model = c.model;
  p.model.ref = start;
  p.family = c.family;
  p.free = c.free;
  p.lower = c.lower;
  p.upper = c.upper;
  p.shape_lower = c.shape_lower;
  p.shape_upper = c.shape_upper;
  p.limits = c.limits;
  return p;
}

// The least-μ run of `solver` whose optimum meets every constraint to the solvers' tolerance.
constexpr double kFeasible = 1e-6;
Best best_of(const std::vector<Run>& runs, analysis::Solver solver) {
  Best b;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const analysis::Optimum& o = runs[i].optimum;
    if (runs[i].solver != solver || !o.best || o.max_violation > kFeasible) continue;
    if (b.run < 0 ||
        o.best->descriptors.specific_resistance < runs[b.run].optimum.best->descriptors.specific_resistance)
      b.run = static_cast<int>(i);
  }
  return b;
}

}  // namespace

std::vector<ReferenceParams> seeded_starts(const Config& c) {
  if (c.starts < 1) throw FieldError("starts", "must be at least 1");
  std::vector<ReferenceParams> out{c.model.ref};
  std::mt19937_64 gen(c.seed);
  for (int i = 1; i < c.starts; ++i) {
    double v[3] = {c.model.ref.Am, c.model.ref.Tset, c.model.ref.delta};
    for (int j = 0; j < 3; ++j) {
      const double u = static_cast<double>(gen() >> 11) * 0x1.0p-53;  // the same on every platform
      if (c.free[j]) v[j] = c.start_lower[j] + u * (c.start_upper[j] - c.start_lower[j]);
    }
    out.push_back({v[0], v[1], v[2]});
  }
  if (c.family == analysis::Family::Bezier) {
    if (c.shape_size < 1 || c.shape_size > static_cast<int>(kMaxShape))
      throw std::runtime_error("the spline family needs 1 to " + std::to_string(kMaxShape) + " ordinates");
    for (ReferenceParams& r : out) {
      std::vector<double> shape = analysis::fit_shape(r, c.shape_size);
      for (double& x : shape) x = std::clamp(x, c.shape_lower, c.shape_upper);
      r.delta = 0.0;
      r.shape = shape;
    }
  }
  return out;
}

Result run(const Config& c, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const analysis::ProgressFn advance =
      progress.phase("optimize", static_cast<std::size_t>(c.starts) * 2 * c.options.max_evaluations);
  Result r;
  r.config = c;
  const std::optional<analysis::GaitPoint> paper = analysis::gait_point(c.model, analysis::paper_fixed_point(), 200);
  if (!paper) throw std::runtime_error("the start reference has no period-1 gait");
  r.paper = *paper;
  r.starts = seeded_starts(c);
  std::vector<std::optional<analysis::GaitPoint>> start_gaits(r.starts.size());
  for (std::size_t i = 0; i < r.starts.size(); ++i)
    r.runs.push_back({analysis::Solver::Slsqp, static_cast<int>(i), {}}),
        r.runs.push_back({analysis::Solver::Cobyla, static_cast<int>(i), {}});
  const unsigned threads = analysis::thread_count(c.threads);
  analysis::parallel_for(r.starts.size(), threads, [&](std::size_t i) {
    sim::WalkerInputs m = c.model;
    m.ref = r.starts[i];
    start_gaits[i] = analysis::gait_point(m, r.paper.gait.fp.x, 200);
  });
  std::function<void(double)> tick = [&advance](double) {
    if (advance) advance();
  };
  analysis::parallel_for(r.runs.size(), threads, [&](std::size_t k) {
    Run& run = r.runs[k];
    run.optimum.solver = run.solver;
    run.optimum.start = r.starts[run.start];
    const std::optional<analysis::GaitPoint>& g = start_gaits[run.start];
    if (g) run.optimum = analysis::optimize(problem(c, r.starts[run.start]), run.solver, *g, c.options, tick);
  });
  r.slsqp = best_of(r.runs, analysis::Solver::Slsqp);
  r.cobyla = best_of(r.runs, analysis::Solver::Cobyla);
  for (Best* b : {&r.slsqp, &r.cobyla})
    if (b->run >= 0)
      b->verification = analysis::verify_gait(c.model, *r.runs[b->run].optimum.best, c.limits, c.verify_steps);

  // The front: from the least-μ optimum, SLSQP under a least speed, each speed alone.
  const Best& from = r.slsqp.run >= 0 ? r.slsqp : r.cobyla;
  if (!c.pareto_speeds.empty() && from.run >= 0) {
    const analysis::GaitPoint& start = *r.runs[from.run].optimum.best;
    r.pareto.resize(c.pareto_speeds.size());
    analysis::parallel_for(r.pareto.size(), threads, [&](std::size_t k) {
      Config ck = c;
      ck.limits.min_speed = c.pareto_speeds[k];
      ParetoPoint& pp = r.pareto[k];
      pp.min_speed = c.pareto_speeds[k];
      pp.optimum = analysis::optimize(problem(ck, start.ref), analysis::Solver::Slsqp, start, c.options, tick);
      if (pp.optimum.best)
        pp.verification = analysis::verify_gait(c.model, *pp.optimum.best, ck.limits, c.verify_steps);
    });
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

const Best& chosen(const Result& r) { return r.slsqp.run >= 0 ? r.slsqp : r.cobyla; }

const analysis::GaitPoint* optimum(const Result& r) {
  const Best& b = chosen(r);
  return b.run >= 0 ? &*r.runs[static_cast<std::size_t>(b.run)].optimum.best : nullptr;
}

nlohmann::json to_json(const analysis::GaitPoint& g, const analysis::GaitLimits& lim) {
  const analysis::GaitDescriptors& d = g.descriptors;
  nlohmann::json multipliers = nlohmann::json::array(), moduli = nlohmann::json::array();
  for (auto z : g.gait.fp.multipliers) multipliers.push_back({z.real(), z.imag()}), moduli.push_back(std::abs(z));
  nlohmann::json cons;
  const auto cv = analysis::constraint_values(g, lim);
  for (std::size_t i = 0; i < cv.size(); ++i) cons[analysis::kConstraintNames[i]] = cv[i];
  nlohmann::json j{{"Tset", g.ref.Tset}};
  if (g.ref.shape.empty())
    j["Am"] = g.ref.Am, j["delta"] = g.ref.delta;
  else
    j["shape"] = g.ref.shape;
  j.update(nlohmann::json{{"fixed_point", {g.gait.fp.x[0], g.gait.fp.x[1], g.gait.fp.x[2]}},
                          {"specific_resistance", d.specific_resistance},
                          {"speed", d.speed},
                          {"step_period", d.step_period},
                          {"step_length", d.step_length},
                          {"multiplier", g.multiplier},
                          {"multipliers", multipliers},
                          {"multiplier_moduli", moduli},
                          {"clearance", d.clearance},
                          {"min_clearance", d.min_clearance},
                          {"peak_torque", g.torque},
                          {"knee_work", d.knee_work},
                          {"constraints", cons}});
  return j;
}

namespace {

nlohmann::json verification_json(const analysis::Verification& v) {
  return {{"steps", v.steps},
          {"min_settling_margin", v.min_settling_margin},
          {"min_clearance", v.min_clearance},
          {"max_torque", v.max_torque},
          {"min_speed", v.min_speed},
          {"drift", v.drift},
          {"multiplier_estimate", v.multiplier_estimate},
          {"holds", v.holds}};
}

nlohmann::json optimum_json(const analysis::Optimum& o, const analysis::GaitLimits& lim) {
  nlohmann::json j{{"solver", analysis::to_string(o.solver)},
                   {"start", o.start.shape.empty() ? nlohmann::json{o.start.Am, o.start.Tset, o.start.delta}
                                                   : nlohmann::json{{"Tset", o.start.Tset}, {"shape", o.start.shape}}},
                   {"evaluations", o.evaluations},
                   {"nlopt_result", o.result},
                   {"max_violation", o.max_violation}};
  j["optimum"] = o.best ? to_json(*o.best, lim) : nlohmann::json(nullptr);
  return j;
}

}  // namespace

io::Dataset to_pareto_dataset(const Result& r) {
  io::Dataset front({"min_speed", "speed", "mu", "Tset", "feasible", "limits_hold"});
  for (const ParetoPoint& p : r.pareto) {
    if (!p.optimum.best) continue;
    const analysis::GaitPoint& g = *p.optimum.best;
    front.add_row({io::number(p.min_speed), io::number(g.descriptors.speed),
                   io::number(g.descriptors.specific_resistance), io::number(g.ref.Tset),
                   p.optimum.max_violation <= kFeasible ? "1" : "0", p.verification.holds ? "1" : "0"});
  }
  return front;
}

nlohmann::json sidecar(const Result& r) {
  const Config& c = r.config;
  const analysis::GaitLimits& lim = c.limits;
  nlohmann::json j;
  j["family"] = analysis::to_string(c.family);
  j["objective"] = "specific_resistance";
  if (c.family == analysis::Family::Eq4) j["free"] = {c.free[0], c.free[1], c.free[2]};
  j["lower"] = c.lower;
  j["upper"] = c.upper;
  j["limits"] = {{"max_multiplier", lim.max_multiplier},
                 {"settle_margin", lim.settle_margin},
                 {"min_clearance", lim.min_clearance},
                 {"max_torque", lim.max_torque},
                 {"min_speed", lim.min_speed ? nlohmann::json(*lim.min_speed) : nlohmann::json(nullptr)},
                 {"min_bending", lim.min_bending}};
  j["R"] = c.model.params.R;
  j["seed"] = c.seed;
  j["xtol_rel"] = c.options.xtol_rel;
  j["paper"] = to_json(r.paper, lim);
  nlohmann::json runs = nlohmann::json::array();
  for (const Run& run : r.runs) runs.push_back(optimum_json(run.optimum, lim));
  j["runs"] = runs;
  const double mu0 = r.paper.descriptors.specific_resistance;
  auto best = [&](const Best& b) -> nlohmann::json {
    if (b.run < 0) return nullptr;
    nlohmann::json o = optimum_json(r.runs[b.run].optimum, lim);
    const double mu = r.runs[b.run].optimum.best->descriptors.specific_resistance;
    o["improvement_percent"] = 100.0 * (mu0 - mu) / mu0;
    o["verification"] = verification_json(b.verification);
    return o;
  };
  j["best"] = {{"SLSQP", best(r.slsqp)}, {"COBYLA", best(r.cobyla)}};
  if (r.slsqp.run >= 0 && r.cobyla.run >= 0) {
    const analysis::GaitPoint &a = *r.runs[r.slsqp.run].optimum.best, &b = *r.runs[r.cobyla.run].optimum.best;
    double dshape = 0.0;
    for (std::size_t k = 0; k < a.ref.shape.size(); ++k)
      dshape = std::max(dshape, std::abs(a.ref.shape[k] - b.ref.shape[k]));
    j["agreement"] = {{"Am", std::abs(a.ref.Am - b.ref.Am)},
                      {"Tset", std::abs(a.ref.Tset - b.ref.Tset)},
                      {"delta", std::abs(a.ref.delta - b.ref.delta)},
                      {"shape", dshape},
                      {"mu_relative", std::abs(a.descriptors.specific_resistance - b.descriptors.specific_resistance) /
                                          a.descriptors.specific_resistance}};
  }
  nlohmann::json front = nlohmann::json::array();
  for (const ParetoPoint& p : r.pareto) {
    analysis::GaitLimits l = lim;
    l.min_speed = p.min_speed;
    nlohmann::json e = optimum_json(p.optimum, l);
    e["min_speed"] = p.min_speed;
    e["verification"] = verification_json(p.verification);
    front.push_back(e);
  }
  j["pareto"] = front;
  return j;
}

Comparison compare(const ComparisonConfig& c) {
  Config bezier = c.eq4;
  bezier.family = analysis::Family::Bezier;
  bezier.pareto_speeds.clear();
  Comparison out{c, run(c.eq4), run(bezier), {}, {}, {}};
  const analysis::GaitPoint* e = optimum(out.eq4);
  const analysis::GaitPoint* b = optimum(out.bezier);
  if (!e || !b) throw std::runtime_error("optimize: an optimisation found no feasible gait");
  out.eq4_optimum = *e;
  out.bezier_optimum = *b;
  const analysis::GaitPoint& best = out.better();
  const sim::Walker w(c.eq4.model.params, best.ref, c.eq4.model.sim());
  sim::Sampler sampler;
  sampler.dt = 1.0 / c.gait_rate;
  sampler.emit = [&](const sim::Sample& s) { out.gait.push_back(s); };
  const sim::WalkResult walked = sim::walk(w, sim::from_section(best.gait.fp.x), c.gait_steps, &sampler);
  if (walked.outcome != sim::Outcome::Walked)
    throw std::runtime_error("optimize: the optimal gait failed: " + std::string(sim::to_string(walked.outcome)));
  return out;
}

namespace {
nlohmann::json table_row(const std::string& name, const analysis::GaitPoint& g, double mu0) {
  const analysis::GaitDescriptors& d = g.descriptors;
  return {{"gait", name},
          {"mu", d.specific_resistance},
          {"improvement_percent", 100.0 * (mu0 - d.specific_resistance) / mu0},
          {"speed", d.speed},
          {"period", d.step_period},
          {"multiplier", g.multiplier},
          {"clearance", d.clearance},
          {"peak_torque", g.torque}};
}
}  // namespace

nlohmann::json sidecar(const Comparison& c) {
  const double mu0 = c.eq4.paper.descriptors.specific_resistance;
  const double mu_e = c.eq4_optimum.descriptors.specific_resistance,
               mu_b = c.bezier_optimum.descriptors.specific_resistance;
  return {{"model", study::to_json(c.config.eq4.model.params)},
          {"eq4", sidecar(c.eq4)},
          {"spline", sidecar(c.bezier)},
          {"table",
           {table_row("paper (eq. 4: A_m 1.2, T_set 0.8, δ 0.2)", c.eq4.paper, mu0),
            table_row("best eq. (4)", c.eq4_optimum, mu0), table_row("best Bézier (spline)", c.bezier_optimum, mu0)}},
          {"improvement_percent", {{"eq4", 100.0 * (mu0 - mu_e) / mu0}, {"spline", 100.0 * (mu0 - mu_b) / mu0}}},
          {"limits_hold", chosen(c.eq4).verification.holds && chosen(c.bezier).verification.holds},
          {"spline_at_or_below_eq4", mu_b <= mu_e}};
}

io::Dataset to_profile_dataset(const Comparison& c) {
  const ReferenceParams& nominal = c.config.eq4.model.ref;
  const double half = swing_half_period(c.config.eq4.model.params);
  const double t_end = c.config.profile_t_end;
  const int n = c.config.profile_samples;
  io::Dataset profiles({"t", "fig9_optimal", "nominal", "eq4", "spline"});
  for (int i = 0; i < n; ++i) {
    const double t = t_end * i / (n - 1);
    profiles.add_row({io::number(t), io::number(t >= half / 2 && t < half ? nominal.Am : 0.0),
                      io::number(knee_reference(nominal, t).f), io::number(knee_reference(c.eq4_optimum.ref, t).f),
                      io::number(knee_reference(c.bezier_optimum.ref, t).f)});
  }
  return profiles;
}

io::Dataset to_gait_dataset(const Comparison& c) {
  const KneedBiped m(c.config.eq4.model.params);
  io::Dataset gait({"t", "step", "phase", "theta1", "theta2", "theta3", "dtheta1", "dtheta2", "dtheta3", "energy",
                    "torque", "clearance", "hip_swing_com", "knee_angle"});
  for (const sim::Sample& s : c.gait) {
    std::vector<std::string> row{io::number(s.t), std::to_string(s.step), std::to_string(s.phase)};
    for (int i = 0; i < 3; ++i) row.push_back(io::number(s.state.th[i]));
    for (int i = 0; i < 3; ++i) row.push_back(io::number(s.state.dth[i]));
    for (double v : {s.energy, s.torque, s.clearance, hip_to_swing_com(m, s.state.th), s.state.th[2] - s.state.th[1]})
      row.push_back(io::number(v));
    gait.add_row(std::move(row));
  }
  return gait;
}

nlohmann::json gait_sidecar(const Comparison& c) {
  return {{"reference", to_json(c.better(), c.config.eq4.limits)}, {"steps", c.config.gait_steps}};
}

nlohmann::json pareto_sidecar(const Comparison& c) {
  return {{"family", "eq4"},
          {"optimum_speed", c.eq4_optimum.descriptors.speed},
          {"optimum_mu", c.eq4_optimum.descriptors.specific_resistance}};
}

}  // namespace kneewalk::study::optimize
