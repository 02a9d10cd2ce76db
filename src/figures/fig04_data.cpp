// Fig. 4: the telescopic-leg biped walking on level ground, its swing-leg mass pumped by eq. (2).
#include <cmath>
#include <limits>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "figures/figure_data.hpp"
#include "study/telescopic.hpp"
#include "io/dataset.hpp"
#include "io/pose_table.hpp"

namespace kneewalk::figures {

namespace {

// One row of the time series, from a state of step `step` at local time `t_local`.
std::vector<std::string> row(const study::telescopic::Setup& s, double t, int step, double t_local, const sim::TelescopicState& st) {
  const LegReference b = leg_reference(s.params, s.ref, t_local);
  const double force = telescopic_motion(s.params, st.th, st.dth, b).u;
  const double energy = telescopic_energy(s.params, st.th, st.dth, b);
  std::vector<std::string> cells{io::number(t), std::to_string(step)};
  for (double v : {st.th[0], st.th[1], st.dth[0], st.dth[1], b.b, b.db, energy, force,
                   telescopic_clearance(s.params, st.th, b.b)})
    cells.push_back(io::number(v));
  return cells;
}

}  // namespace

void fig04_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const study::telescopic::Setup setup = study::telescopic::setup(spec);
  const sim::TelescopicWalker w = study::telescopic::walker(setup);
  const auto start = spec.numbers("simulation.start");
  const auto fp = study::telescopic::gait(spec, w);
  if (!fp.converged) throw std::runtime_error(spec.path() + ": no fixed point of the telescopic gait near simulation.start");
  const sim::TelescopicStep gait = w.step(sim::telescopic_from_section(fp.x));

  // Sustained: from a start far from the gait the walker settles onto it.
  const auto far = spec.numbers("simulation.far_start");
  if (far.size() != 3) throw std::runtime_error(spec.path() + ": simulation.far_start needs th1, dth1, dth2");
  const int far_steps = spec.integer("simulation.far_steps", 100);
  const sim::TelescopicWalk settle = sim::walk(w, sim::telescopic_from_section({far[0], far[1], far[2]}), far_steps);
  const double far_distance = settle.outcome == sim::Outcome::Walked
                                  ? (sim::telescopic_to_section(settle.steps.back().next) - fp.x).norm()
                                  : std::numeric_limits<double>::infinity();

  // The steady gait from the fixed point, recorded on the dense output.
  const int steps = spec.integer("simulation.steps", 4);
  const double dt = 1.0 / spec.number("simulation.rate");
  const double stick_dt = spec.number("simulation.stick_interval");
  io::Dataset d({"t", "step", "theta1", "theta2", "dtheta1", "dtheta2", "b2", "db2", "energy", "force", "clearance"});
  io::Dataset sticks(io::pose_columns());
  sim::TelescopicState s = sim::telescopic_from_section(fp.x);
  double t = 0.0, x_foot = 0.0, stick_next = 0.0, clearance_min = std::numeric_limits<double>::infinity();
  double rise_min = std::numeric_limits<double>::infinity();
  std::vector<double> periods;
  for (int i = 0; i < steps; ++i) {
    std::vector<sim::TelescopicSample> samples;
    sim::TelescopicSampler sampler;
    sampler.dt = dt;
    sampler.next_t = std::ceil(t / dt) * dt;
    sampler.step = i;
    sampler.emit = [&](const sim::TelescopicSample& smp) { samples.push_back(smp); };
    const sim::TelescopicStep r = w.step(s, x_foot, t, &sampler);
    if (r.outcome != sim::Outcome::Walked)
      throw std::runtime_error("the telescopic gait failed in step " + std::to_string(i) + ": " +
                               std::string(sim::to_string(r.outcome)));
    // Exact rows just after the previous heel strike and just before this one (at the same time
    // as the next step's first row), the grid samples strictly between.
    d.add_row(row(setup, t, i, 0.0, r.start));
    double b_min = setup.params.b1, e_at_b_min = r.energy_start;  // at the end of shortening
    for (const sim::TelescopicSample& smp : samples) {
      if (smp.t <= t + 1e-9 || smp.t >= t + r.duration - 1e-9) continue;
      d.add_row(row(setup, smp.t, i, smp.t - t, smp.state));
      clearance_min = std::min(clearance_min, smp.clearance);
      if (smp.b.b < b_min) b_min = smp.b.b, e_at_b_min = smp.energy;
      if (smp.t >= stick_next - 1e-9) {
        sticks.add_row(io::pose_cells(telescopic_pose(setup.params, smp.state.th, smp.b.b, smp.x_foot, smp.t, i)));
        stick_next += stick_dt;
      }
    }
    d.add_row(row(setup, t + r.duration, i, r.duration, r.before_impact));
    rise_min = std::min(rise_min, e_at_b_min - r.energy_start);
    periods.push_back(r.duration);
    t += r.duration;
    s = r.next;
    x_foot = r.x_foot_next;
  }

  std::vector<double> moduli;
  nlohmann::json multipliers = nlohmann::json::array();  // [re, im] pairs, the moduli beside them
  for (auto m : fp.multipliers) moduli.push_back(std::abs(m)), multipliers.push_back({m.real(), m.imag()});
  const nlohmann::json meta{{"figure", spec.id()},
                            {"telescopic", to_json(setup)},
                            {"start", start},
                            {"far_start", far},
                            {"far_steps", far_steps},
                            {"far_outcome", sim::to_string(settle.outcome)},
                            {"far_final_distance", far_distance},
                            {"rate", spec.number("simulation.rate")},
                            {"fixed_point", {fp.x[0], fp.x[1], fp.x[2]}},
                            {"fixed_point_residual", fp.residual},
                            {"multipliers", multipliers},
                            {"multiplier_moduli", moduli},
                            {"spectral_radius", fp.spectral_radius()},
                            {"stable", fp.stable()},
                            {"period", gait.duration},
                            {"Tset", setup.ref.Tset},
                            {"period_minus_Tset", gait.duration - setup.ref.Tset},
                            {"step_length", gait.step_length},
                            {"speed", gait.step_length / gait.duration},
                            {"pumping_work", gait.pumping_work},
                            {"shortening_work", gait.shortening_work},
                            {"lengthening_work", gait.pumping_work - gait.shortening_work},
                            {"impact_loss", gait.impact_loss},
                            {"pumping_work_minus_impact_loss", gait.pumping_work - gait.impact_loss},
                            {"energy_start", gait.energy_start},
                            {"min_clearance_in_swing", clearance_min},
                            {"steady_step_periods", periods},
                            // Measured on the recording: the smallest rise over the shown steps.
                            {"energy_rise_while_shortening", rise_min}};
  io::write_dataset(dataset_path(dir, spec.id()), d, meta);
  io::write_dataset(dataset_path(dir, spec.id(), "_sticks"), sticks, meta);
}

}  // namespace kneewalk::figures
