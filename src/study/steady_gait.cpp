#include "study/steady_gait.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <nlohmann/json.hpp>

#include "io/pose_table.hpp"
#include "study/params_json.hpp"

namespace kneewalk::study::steady_gait {

namespace {

// Walks from c.init until the window's end, keeping samples at c.rate within the window.
void record(const sim::Walker& w, const Config& c, Result& r) {
  sim::Sampler sampler;
  sampler.dt = 1.0 / c.rate;
  sampler.emit = [&](const sim::Sample& s) {
    if (s.t >= c.t_from - 1e-9 && s.t <= c.t_end + 1e-9) r.samples.push_back(s);
  };
  sim::JointState js = sim::from_section(c.init);
  double x_foot = 0.0, t = 0.0;
  for (int i = 0; t < c.t_end; ++i) {
    sampler.step = i;
    const sim::StepResult step = w.step(js, x_foot, t, &sampler);
    if (step.outcome != sim::Outcome::Walked)
      throw std::runtime_error("the gait failed at t = " + std::to_string(t) +
                               " s: " + std::string(sim::to_string(step.outcome)));
    if (t + step.duration >= c.t_from && t + step.duration <= c.t_end) r.step_periods.push_back(step.duration);
    t += step.duration;
    js = step.next;
    x_foot = step.x_foot_next;
  }
}

// The facts the figures show, measured on the recording.
void measure(const sim::Walker& w, Result& r) {
  // eq. (10)'s denominator K = −Nᵀ L⁻¹ M⁻¹ S = −Sᵀ M⁻¹ S (L⁻¹ = L, Nᵀ L = −Sᵀ): the singular
  // posture of ref. [6] would be K = 0. Its largest value over the recording.
  r.knee_gain_max = -INFINITY;
  const Vec3 S(0.0, -1.0, 1.0);
  // Each bending episode: energy at peak flexion minus energy when the knee starts to bend.
  double e_start = 0.0, ep_peak_knee = 0.0, ep_peak_energy = 0.0;
  // An episode already under way when the window opens is skipped: its start is not seen.
  bool bending = !r.samples.empty() && r.samples.front().state.th[2] > r.samples.front().state.th[1];
  bool seen_start = false;
  for (const sim::Sample& s : r.samples) {
    const double knee = s.state.th[2] - s.state.th[1];
    r.knee_gain_max = std::max(r.knee_gain_max, -S.dot(dynamics(w.model(), s.state.th, s.state.dth).M.ldlt().solve(S)));
    if (knee > 0.05) r.min_clearance_knee_bent = std::min(r.min_clearance_knee_bent, s.clearance);
    r.knee_angle_max = std::max(r.knee_angle_max, knee);
    if (!bending && knee > 0.0) {
      bending = seen_start = true;
      e_start = s.energy;
      ep_peak_knee = 0.0;
    }
    if (bending && knee > ep_peak_knee) ep_peak_knee = knee, ep_peak_energy = s.energy;
    if (bending && knee == 0.0) {
      bending = false;
      if (seen_start) r.energy_rise_while_bending = std::min(r.energy_rise_while_bending, ep_peak_energy - e_start);
      r.energy_change_while_stretching = std::max(r.energy_change_while_stretching, s.energy - ep_peak_energy);
    }
  }
}

double restored(const KneedBiped& m, const sim::StepResult& step) {
  return total_energy(m, step.before_impact.th, step.before_impact.dth) -
         total_energy(m, step.start.th, step.start.dth);
}

// Section 5.1's two statements, walked from the gait's fixed point x: with T_set long and no
// delay "a collision at the ground may occur before straightening the knee", and the delay δ
// restores more energy than none (one step each, T_set kept).
Section51 section51(const sim::Walker& w, const Vec3& x, const Section51Config& c) {
  const BipedParams& p = w.params();
  const sim::JointState start = sim::from_section(x);
  const sim::Walker slow(p, {w.reference().Am, c.Tset, 0.0}, w.options());
  const sim::WalkResult walk = sim::walk(slow, start, c.steps);
  const sim::StepResult with_delay = w.step(start);
  const sim::StepResult no_delay = sim::Walker(p, {w.reference().Am, w.reference().Tset, 0.0}, w.options()).step(start);
  Section51 s;
  s.long_Tset_outcome = walk.outcome;
  s.long_Tset_steps_walked = static_cast<int>(walk.steps.size()) - (walk.outcome == sim::Outcome::Walked ? 0 : 1);
  s.restored_with_delay = restored(w.model(), with_delay);
  s.restored_without_delay = restored(w.model(), no_delay);
  s.with_delay_outcome = with_delay.outcome;
  s.no_delay_outcome = no_delay.outcome;
  return s;
}

}  // namespace

Result run(const Config& c) {
  const sim::Walker w(c.params, c.ref);
  Result r;
  r.config = c;
  record(w, c, r);
  r.gait = analysis::find_gait(w, analysis::paper_fixed_point());
  measure(w, r);
  r.descriptors = analysis::describe(w.params(), r.gait.step);
  // Over the steady step, the energy the knee cycle restores (phase II conserves it) against
  // the heel strike's loss.
  r.restored_per_step = restored(w.model(), r.gait.step);
  if (c.section51) r.section51 = section51(w, r.gait.fp.x, *c.section51);
  return r;
}

io::Dataset time_series(const Result& r) {
  const KneedBiped m(r.config.params);
  io::Dataset d({"t", "step", "phase", "theta1", "theta2", "theta3", "dtheta1", "dtheta2", "dtheta3", "energy",
                 "torque", "clearance", "hip_swing_com", "knee_angle"});
  for (const sim::Sample& s : r.samples) {
    std::vector<std::string> row{io::number(s.t), std::to_string(s.step), std::to_string(s.phase)};
    for (int i = 0; i < 3; ++i) row.push_back(io::number(s.state.th[i]));
    for (int i = 0; i < 3; ++i) row.push_back(io::number(s.state.dth[i]));
    for (double v : {s.energy, s.torque, s.clearance, hip_to_swing_com(m, s.state.th), s.state.th[2] - s.state.th[1]})
      row.push_back(io::number(v));
    d.add_row(std::move(row));
  }
  return d;
}

io::Dataset poses(const Result& r) {
  const KneedBiped m(r.config.params);
  io::Dataset d(io::pose_columns());
  for (const sim::Sample& s : r.samples) d.add_row(io::pose_cells(pose(m, s.state.th, s.x_foot, s.t, s.step)));
  return d;
}

nlohmann::json sidecar(const Result& r) {
  const Config& c = r.config;
  const analysis::GaitFixedPoint& g = r.gait;
  const analysis::GaitDescriptors& d = r.descriptors;
  double mean = 0.0;
  for (double T : r.step_periods) mean += T / r.step_periods.size();
  const sim::JointState fp = sim::from_section(g.fp.x);
  std::vector<double> moduli;
  nlohmann::json multipliers = nlohmann::json::array();  // [re, im] pairs, the moduli beside them
  for (auto m : g.fp.multipliers) moduli.push_back(std::abs(m)), multipliers.push_back({m.real(), m.imag()});
  const double period = g.fp.converged ? g.step.duration : 0.0;
  nlohmann::json meta{{"fixed_point_state", {fp.th[0], fp.th[1], fp.th[2], fp.dth[0], fp.dth[1], fp.dth[2]}},
                      {"multipliers", multipliers},
                      {"multiplier_moduli", moduli},
                      {"spectral_radius", g.fp.spectral_radius()},
                      {"knee_lock_loss", g.step.knee_lock_loss},
                      {"impact_loss", g.step.impact_loss},
                      {"scuffed", d.scuffed},
                      {"midswing_clearance", d.clearance},
                      {"speed", d.speed},
                      {"specific_resistance", d.specific_resistance},
                      {"min_clearance_knee_bent", r.min_clearance_knee_bent},
                      {"knee_angle_max", r.knee_angle_max},
                      {"energy_rise_while_bending", r.energy_rise_while_bending},
                      {"model", to_json(c.params)},
                      {"reference", to_json(c.ref)},
                      {"init", {c.init[0], c.init[1], c.init[2]}},
                      {"window", {c.t_from, c.t_end}},
                      {"rate", c.rate},
                      {"steady_step_periods", r.step_periods},
                      {"steady_step_period", mean},
                      {"fixed_point_period", period},
                      {"steady_minus_fixed_point_period", mean - period},
                      {"fixed_point", {g.fp.x[0], g.fp.x[1], g.fp.x[2]}},
                      {"energy_change_while_stretching", r.energy_change_while_stretching},
                      {"knee_gain_max", r.knee_gain_max},
                      {"restored_per_step", r.restored_per_step},
                      {"restoration_minus_impact_loss", r.restored_per_step - g.step.impact_loss}};
  if (r.section51) {
    const Section51& s = *r.section51;
    const bool walked = s.with_delay_outcome == sim::Outcome::Walked && s.no_delay_outcome == sim::Outcome::Walked;
    meta["section51"] = {
        {"long_Tset", c.section51->Tset},
        {"long_Tset_steps_walked", s.long_Tset_steps_walked},
        {"long_Tset_outcome", std::string(sim::to_string(s.long_Tset_outcome))},
        {"long_Tset_strikes_before_knee_straight", s.long_Tset_outcome == sim::Outcome::SettlingTimeViolated},
        {"restored_with_delay", s.restored_with_delay},
        {"restored_without_delay", s.restored_without_delay},
        {"no_delay_outcome", std::string(sim::to_string(s.no_delay_outcome))},
        {"delay_restores_more", walked && s.restored_with_delay > s.restored_without_delay}};
  }
  return meta;
}

}  // namespace kneewalk::study::steady_gait
