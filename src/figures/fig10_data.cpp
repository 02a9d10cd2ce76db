// Figs. 10 and 11: the steady gait, recorded on the dense output after a long transient.
#include <cmath>
#include <nlohmann/json.hpp>

#include "study/params_json.hpp"
#include "analysis/gait.hpp"
#include "figures/figure_data.hpp"
#include "io/dataset.hpp"
#include "io/pose_table.hpp"

namespace kneewalk::figures {

namespace {

struct Recording {
  std::vector<sim::Sample> samples;
  std::vector<double> step_periods;  // of the steps that end inside the window
};

// Walks from the spec's start until `t_end`, keeping samples at `rate` within [t_from, t_end].
Recording record(const sim::Walker& w, const Vec3& start, double t_from, double t_end, double rate) {
  Recording rec;
  sim::Sampler sampler;
  sampler.dt = 1.0 / rate;
  sampler.emit = [&](const sim::Sample& s) {
    if (s.t >= t_from - 1e-9 && s.t <= t_end + 1e-9) rec.samples.push_back(s);
  };
  sim::JointState js = sim::from_section(start);
  double x_foot = 0.0, t = 0.0;
  for (int i = 0; t < t_end; ++i) {
    sampler.step = i;
    const sim::StepResult r = w.step(js, x_foot, t, &sampler);
    if (r.outcome != sim::Outcome::Walked)
      throw std::runtime_error("the gait failed at t = " + std::to_string(t) + " s: " + std::string(sim::to_string(r.outcome)));
    if (t + r.duration >= t_from && t + r.duration <= t_end) rec.step_periods.push_back(r.duration);
    t += r.duration;
    js = r.next;
    x_foot = r.x_foot_next;
  }
  return rec;
}

// Section 5.1's two statements about the reference, walked from the gait's fixed point x:
// with T_set = 1.2 s and no delay "a collision at the ground may occur before straightening the
// knee", and the delay δ restores more energy than none (one step each, T_set kept).
nlohmann::json section51(const Spec& spec, const sim::Walker& w, const Vec3& x) {
  const BipedParams& p = w.params();
  const sim::JointState start = sim::from_section(x);
  const sim::Walker slow(p, {w.reference().Am, spec.number("section51.Tset"), 0.0}, w.options());
  const sim::WalkResult walk = sim::walk(slow, start, spec.integer("section51.steps", 20));
  const sim::Outcome end = walk.outcome;
  auto restored = [&](const sim::StepResult& r) {
    return total_energy(w.model(), r.before_impact.th, r.before_impact.dth) - total_energy(w.model(), r.start.th, r.start.dth);
  };
  const sim::StepResult with_delay = w.step(start);
  const sim::StepResult no_delay = sim::Walker(p, {w.reference().Am, w.reference().Tset, 0.0}, w.options()).step(start);
  const bool walked = with_delay.outcome == sim::Outcome::Walked && no_delay.outcome == sim::Outcome::Walked;
  return {{"long_Tset", spec.number("section51.Tset")},
          {"long_Tset_steps_walked", static_cast<int>(walk.steps.size()) - (end == sim::Outcome::Walked ? 0 : 1)},
          {"long_Tset_outcome", std::string(sim::to_string(end))},
          {"long_Tset_strikes_before_knee_straight", end == sim::Outcome::SettlingTimeViolated},
          {"restored_with_delay", restored(with_delay)},
          {"restored_without_delay", restored(no_delay)},
          {"no_delay_outcome", std::string(sim::to_string(no_delay.outcome))},
          {"delay_restores_more", walked && restored(with_delay) > restored(no_delay)}};
}

nlohmann::json gait_meta(const Spec& spec, const sim::Walker& w, const Recording& rec) {
  const analysis::GaitFixedPoint g = analysis::find_gait(w, analysis::paper_fixed_point());
  double mean = 0.0;
  for (double T : rec.step_periods) mean += T / rec.step_periods.size();
  const sim::JointState fp = sim::from_section(g.fp.x);
  std::vector<double> moduli;
  nlohmann::json multipliers = nlohmann::json::array();  // [re, im] pairs, the moduli beside them
  for (auto m : g.fp.multipliers) moduli.push_back(std::abs(m)), multipliers.push_back({m.real(), m.imag()});
  // Facts the figure shows, measured on the recording (the claims in paper/claims.toml read them).
  double clearance_bent = 1e9, knee_max = 0.0, energy_rise = 1e9, energy_stretch = -1e9;
  // eq. (10)'s denominator K = −Nᵀ L⁻¹ M⁻¹ S = −Sᵀ M⁻¹ S (L⁻¹ = L, Nᵀ L = −Sᵀ): the singular
  // posture of ref. [6] would be K = 0. Its largest value over the recording.
  double knee_gain_max = -INFINITY;
  const Vec3 S(0.0, -1.0, 1.0);
  // Each bending episode: energy at peak flexion minus energy when the knee starts to bend.
  double e_start = 0.0, ep_peak_knee = 0.0, ep_peak_energy = 0.0;
  // An episode already under way when the window opens is skipped: its start is not seen.
  bool bending = !rec.samples.empty() && rec.samples.front().state.th[2] > rec.samples.front().state.th[1];
  bool seen_start = false;
  for (const sim::Sample& s : rec.samples) {
    const double knee = s.state.th[2] - s.state.th[1];
    knee_gain_max = std::max(knee_gain_max, -S.dot(dynamics(w.model(), s.state.th, s.state.dth).M.ldlt().solve(S)));
    if (knee > 0.05) clearance_bent = std::min(clearance_bent, s.clearance);
    knee_max = std::max(knee_max, knee);
    if (!bending && knee > 0.0) {
      bending = seen_start = true;
      e_start = s.energy;
      ep_peak_knee = 0.0;
    }
    if (bending && knee > ep_peak_knee) ep_peak_knee = knee, ep_peak_energy = s.energy;
    if (bending && knee == 0.0) {
      bending = false;
      if (seen_start) energy_rise = std::min(energy_rise, ep_peak_energy - e_start);
      energy_stretch = std::max(energy_stretch, s.energy - ep_peak_energy);
    }
  }
  const analysis::GaitDescriptors d = analysis::describe(w.params(), g.step);
  // Over the steady step, the energy the knee cycle restores (phase II conserves it) against
  // the heel strike's loss.
  const double restored = total_energy(w.model(), g.step.before_impact.th, g.step.before_impact.dth) -
                          total_energy(w.model(), g.step.start.th, g.step.start.dth);
  nlohmann::json meta{{"figure", spec.id()},
          {"fixed_point_state", {fp.th[0], fp.th[1], fp.th[2], fp.dth[0], fp.dth[1], fp.dth[2]}},
          {"multipliers", multipliers},
          {"multiplier_moduli", moduli},
          {"spectral_radius", g.fp.spectral_radius()},
          {"knee_lock_loss", g.step.knee_lock_loss},
          {"impact_loss", g.step.impact_loss},
          {"scuffed", d.scuffed},
          {"midswing_clearance", d.clearance},
          {"speed", d.speed},
          {"specific_resistance", d.specific_resistance},
          {"min_clearance_knee_bent", clearance_bent},
          {"knee_angle_max", knee_max},
          {"energy_rise_while_bending", energy_rise},
          {"model", study::to_json(w.params())},
          {"reference", study::to_json(w.reference())},
          {"init", spec.numbers("simulation.init")},
          {"window", spec.numbers("simulation.window")},
          {"rate", spec.number("simulation.rate")},
          {"steady_step_periods", rec.step_periods},
          {"steady_step_period", mean},
          {"fixed_point_period", g.fp.converged ? g.step.duration : 0.0},
          {"steady_minus_fixed_point_period", mean - (g.fp.converged ? g.step.duration : 0.0)},
          {"fixed_point", {g.fp.x[0], g.fp.x[1], g.fp.x[2]}},
          {"energy_change_while_stretching", energy_stretch},
          {"knee_gain_max", knee_gain_max},
          {"restored_per_step", restored},
          {"restoration_minus_impact_loss", restored - g.step.impact_loss}};
  if (spec.has("section51")) meta["section51"] = section51(spec, w, g.fp.x);
  return meta;
}

Vec3 start_of(const Spec& spec) {
  const auto v = spec.numbers("simulation.init");
  if (v.size() != 3) throw std::runtime_error(spec.path() + ": simulation.init needs th1, dth1, dth2");
  return {v[0], v[1], v[2]};
}

}  // namespace

void fig10_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const sim::Walker w(spec.biped(), spec.reference());
  const auto window = spec.numbers("simulation.window");
  const Recording rec = record(w, start_of(spec), window.at(0), window.at(1), spec.number("simulation.rate"));
  io::Dataset d({"t", "step", "phase", "theta1", "theta2", "theta3", "dtheta1", "dtheta2", "dtheta3", "energy",
                 "torque", "clearance", "hip_swing_com", "knee_angle"});
  const KneedBiped& m = w.model();
  for (const sim::Sample& s : rec.samples) {
    std::vector<std::string> row{io::number(s.t), std::to_string(s.step), std::to_string(s.phase)};
    for (int i = 0; i < 3; ++i) row.push_back(io::number(s.state.th[i]));
    for (int i = 0; i < 3; ++i) row.push_back(io::number(s.state.dth[i]));
    for (double v : {s.energy, s.torque, s.clearance, hip_to_swing_com(m, s.state.th), s.state.th[2] - s.state.th[1]})
      row.push_back(io::number(v));
    d.add_row(std::move(row));
  }
  io::write_dataset(dataset_path(dir, spec.id()), d, gait_meta(spec, w, rec));
}

void fig11_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const sim::Walker w(spec.biped(), spec.reference());
  const auto window = spec.numbers("simulation.window");
  const Recording rec = record(w, start_of(spec), window.at(0), window.at(1), spec.number("simulation.rate"));
  io::Dataset d(io::pose_columns());
  for (const sim::Sample& s : rec.samples) d.add_row(io::pose_cells(pose(w.model(), s.state.th, s.x_foot, s.t, s.step)));
  io::write_dataset(dataset_path(dir, spec.id()), d, gait_meta(spec, w, rec));
}

}  // namespace kneewalk::figures
