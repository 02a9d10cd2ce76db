// Fig. 2: the optimal pumping cycle with lengths taken from the kneed robot's swing leg.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "study/params_json.hpp"
#include "analysis/pumping.hpp"
#include "compute/figure_data.hpp"
#include "io/dataset.hpp"
#include "model/double_pendulum.hpp"

namespace kneewalk::figures {

void fig02_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const KneedBiped model(spec.biped());
  const BipedParams& bp = model.params();
  const double flexion = spec.number("pendulum.flexion");
  // Section 4's virtual telescopic pendulum: pivot (hip) to the swing leg's centre of mass,
  // straight (long) and at the knee flexion A_m (short).
  analysis::PumpingParams p;
  p.l_long = pendulum_pivot_to_com(model, 0.0, {});
  p.l_short = pendulum_pivot_to_com(model, 0.0, {.f = flexion});
  p.theta0 = spec.number("pendulum.theta0");
  p.mass = bp.m2 + bp.m3;
  p.g = bp.g;
  sim::Tolerances tol;
  tol.abs = tol.rel = spec.number("simulation.tolerance");
  const analysis::PumpingCycle cycle = analysis::optimal_pumping_cycle(p, 1.0 / spec.number("simulation.rate"), tol);

  io::Dataset d({"t", "theta", "dtheta", "length", "x", "z", "energy"});
  for (const analysis::PendulumPoint& s : cycle.path)
    d.add_row({io::number(s.t), io::number(s.theta), io::number(s.dtheta), io::number(s.length),
               io::number(s.length * std::sin(s.theta)), io::number(-s.length * std::cos(s.theta)),
               io::number(s.energy)});

  nlohmann::json points;
  const char* names[] = {"A", "B", "C", "D", "E"};
  for (int i = 0; i < 5; ++i) {
    const analysis::PendulumPoint& q = cycle.points[i];
    points[names[i]] = {
        {"t", q.t}, {"theta", q.theta}, {"dtheta", q.dtheta}, {"length", q.length}, {"energy", q.energy}};
  }
  const auto& [A, B, C, D, E] = cycle.points;
  const double theta_d_closed = analysis::pumped_amplitude(p.l_long, p.l_short, p.theta0);
  // Section 3: along A → E "the increase of total mechanical energy is maximized". The same half
  // swing with either switch moved earlier or later by the spec's offsets (fractions of the
  // A → B time) gains less.
  const double t_ab = cycle.points[1].t;
  const double optimal_gain = analysis::pumping_gain(p, 0.0, 0.0, tol);
  nlohmann::json shifted = nlohmann::json::array();
  bool maximal = true;
  const std::vector<double> offsets =
      spec.has("switching.offsets") ? spec.numbers("switching.offsets") : std::vector<double>{};
  for (double fs : offsets)
    for (double fl : offsets) {
      const bool optimal = fs == 0.0 && fl == 0.0;
      const double gain = optimal ? optimal_gain : analysis::pumping_gain(p, fs * t_ab, fl * t_ab, tol);
      maximal = maximal && (optimal || gain < optimal_gain);
      shifted.push_back({{"shorten_offset", fs * t_ab}, {"lengthen_offset", fl * t_ab}, {"energy_gain", gain}});
    }
  const nlohmann::json meta{
      {"figure", spec.id()},
      {"model", study::to_json(bp)},
      {"flexion", flexion},
      {"mass", p.mass},
      {"l_long", p.l_long},
      {"l_short", p.l_short},
      {"theta_A", A.theta},
      {"theta_D", D.theta},
      {"theta_D_closed_form", theta_d_closed},
      {"amplitude_error", std::abs(D.theta - theta_d_closed)},
      {"amplitude_gain", D.theta - std::abs(A.theta)},
      {"points", points},
      {"energy_rise_BC", C.energy - B.energy},
      {"energy_change_DE", E.energy - D.energy},
      {"energy_gain", E.energy - A.energy},
      {"switching",
       {{"optimal_gain", optimal_gain}, {"shifted", shifted}, {"optimal_is_largest", !offsets.empty() && maximal}}},
      // Along each arc the energy is conserved: the integrator's drift.
      {"arc_energy_drift", std::max(std::abs(B.energy - A.energy), std::abs(D.energy - C.energy))}};
  io::write_dataset(dataset_path(dir, spec.id()), d, meta);
}

}  // namespace kneewalk::figures
