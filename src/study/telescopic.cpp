#include "study/telescopic.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "analysis/telescopic_gait.hpp"
#include "io/pose_table.hpp"
#include "model/fields.hpp"

namespace kneewalk::study::telescopic {

nlohmann::json to_json(const Setup& s) {
  nlohmann::json model = nlohmann::json::object(), reference = nlohmann::json::object();
  for (const auto& f : telescopic_fields()) model[f.name] = s.params.*f.member;
  for (const auto& f : telescopic_reference_fields()) reference[f.name] = s.ref.*f.member;
  return {{"file", std::filesystem::path(s.path).filename().string()}, {"model", model}, {"reference", reference}};
}

sim::TelescopicWalker walker(const Setup& s, double tolerance) {
  sim::SimOptions opt;
  opt.scuffing = sim::Scuffing::Ignored;
  opt.tol.abs = opt.tol.rel = tolerance;
  return sim::TelescopicWalker(s.params, s.ref, opt);
}

analysis::FixedPoint<3> gait(const Config& c, const sim::TelescopicWalker& w) {
  if (!c.start) throw std::runtime_error(c.source + ": simulation.start needs th1, dth1, dth2");
  return analysis::find_telescopic_gait(w, *c.start);
}

Result run(const Config& c, const Progress& progress) {
  const sim::TelescopicWalker w = walker(c.setup);
  Result r;
  r.config = c;
  r.fixed_point = gait(c, w);
  const analysis::FixedPoint<3>& fp = r.fixed_point;
  if (!fp.converged)
    throw std::runtime_error(c.source + ": no fixed point of the telescopic gait near simulation.start");
  r.gait = w.step(sim::telescopic_from_section(fp.x));

  // Sustained: from a start far from the gait the walker settles onto it.
  if (c.far_start) {
    const sim::TelescopicWalk settle = sim::walk(w, sim::telescopic_from_section(*c.far_start), c.far_steps);
    r.far_outcome = settle.outcome;
    r.far_final_distance = settle.outcome == sim::Outcome::Walked
                               ? (sim::telescopic_to_section(settle.steps.back().next) - fp.x).norm()
                               : std::numeric_limits<double>::infinity();
  }

  // The steady gait from the fixed point, recorded on the dense output.
  const double dt = 1.0 / c.rate;
  sim::TelescopicState s = sim::telescopic_from_section(fp.x);
  double t = 0.0, x_foot = 0.0, stick_next = 0.0;
  r.min_clearance = r.energy_rise = std::numeric_limits<double>::infinity();
  const analysis::ProgressFn advance = progress.phase("telescopic", static_cast<std::size_t>(c.steps));
  for (int i = 0; i < c.steps; ++i) {
    std::vector<sim::TelescopicSample> samples;
    sim::TelescopicSampler sampler;
    sampler.dt = dt;
    sampler.next_t = std::ceil(t / dt) * dt;
    sampler.step = i;
    sampler.emit = [&](const sim::TelescopicSample& smp) { samples.push_back(smp); };
    const sim::TelescopicStep step = w.step(s, x_foot, t, &sampler);
    if (step.outcome != sim::Outcome::Walked)
      throw std::runtime_error("the telescopic gait failed in step " + std::to_string(i) + ": " +
                               std::string(sim::to_string(step.outcome)));
    // Exact rows just after the previous heel strike and just before this one (at the same time
    // as the next step's first row), the grid samples strictly between.
    r.series.push_back({t, i, 0.0, step.start});
    double b_min = c.setup.params.b1, e_at_b_min = step.energy_start;  // at the end of shortening
    for (const sim::TelescopicSample& smp : samples) {
      if (smp.t <= t + 1e-9 || smp.t >= t + step.duration - 1e-9) continue;
      r.series.push_back({smp.t, i, smp.t - t, smp.state});
      r.min_clearance = std::min(r.min_clearance, smp.clearance);
      if (smp.b.b < b_min) b_min = smp.b.b, e_at_b_min = smp.energy;
      if (smp.t >= stick_next - 1e-9) {
        r.sticks.push_back(telescopic_pose(c.setup.params, smp.state.th, smp.b.b, smp.x_foot, smp.t, i));
        stick_next += c.stick_interval;
      }
    }
    r.series.push_back({t + step.duration, i, step.duration, step.before_impact});
    r.energy_rise = std::min(r.energy_rise, e_at_b_min - step.energy_start);
    r.periods.push_back(step.duration);
    t += step.duration;
    s = step.next;
    x_foot = step.x_foot_next;
    if (advance) advance();
  }
  return r;
}

io::Dataset time_series(const Result& r) {
  const Setup& s = r.config.setup;
  io::Dataset d({"t", "step", "theta1", "theta2", "dtheta1", "dtheta2", "b2", "db2", "energy", "force", "clearance"});
  for (const SeriesPoint& p : r.series) {
    const sim::TelescopicState& st = p.state;
    const LegReference b = leg_reference(s.params, s.ref, p.t_local);
    const double force = telescopic_motion(s.params, st.th, st.dth, b).u;
    const double energy = telescopic_energy(s.params, st.th, st.dth, b);
    std::vector<std::string> cells{io::number(p.t), std::to_string(p.step)};
    for (double v : {st.th[0], st.th[1], st.dth[0], st.dth[1], b.b, b.db, energy, force,
                     telescopic_clearance(s.params, st.th, b.b)})
      cells.push_back(io::number(v));
    d.add_row(std::move(cells));
  }
  return d;
}

io::Dataset sticks(const Result& r) {
  io::Dataset d(io::pose_columns());
  for (const WalkerPose& p : r.sticks) d.add_row(io::pose_cells(p));
  return d;
}

nlohmann::json sidecar(const Result& r) {
  const Config& c = r.config;
  const analysis::FixedPoint<3>& fp = r.fixed_point;
  const sim::TelescopicStep& g = r.gait;
  std::vector<double> moduli;
  nlohmann::json multipliers = nlohmann::json::array();  // [re, im] pairs, the moduli beside them
  for (auto m : fp.multipliers) moduli.push_back(std::abs(m)), multipliers.push_back({m.real(), m.imag()});
  auto triple = [](const std::optional<Vec3>& v) {
    return v ? nlohmann::json{(*v)[0], (*v)[1], (*v)[2]} : nlohmann::json();
  };
  return {{"telescopic", to_json(c.setup)},
          {"start", triple(c.start)},
          {"far_start", triple(c.far_start)},
          {"far_steps", c.far_steps},
          {"far_outcome", sim::to_string(r.far_outcome)},
          {"far_final_distance", r.far_final_distance},
          {"rate", c.rate},
          {"fixed_point", {fp.x[0], fp.x[1], fp.x[2]}},
          {"fixed_point_residual", fp.residual},
          {"multipliers", multipliers},
          {"multiplier_moduli", moduli},
          {"spectral_radius", fp.spectral_radius()},
          {"stable", fp.stable()},
          {"period", g.duration},
          {"Tset", c.setup.ref.Tset},
          {"period_minus_Tset", g.duration - c.setup.ref.Tset},
          {"step_length", g.step_length},
          {"speed", g.step_length / g.duration},
          {"pumping_work", g.pumping_work},
          {"shortening_work", g.shortening_work},
          {"lengthening_work", g.pumping_work - g.shortening_work},
          {"impact_loss", g.impact_loss},
          {"pumping_work_minus_impact_loss", g.pumping_work - g.impact_loss},
          {"energy_start", g.energy_start},
          {"min_clearance_in_swing", r.min_clearance},
          {"steady_step_periods", r.periods},
          // Measured on the recording: the smallest rise over the shown steps.
          {"energy_rise_while_shortening", r.energy_rise}};
}

}  // namespace kneewalk::study::telescopic
