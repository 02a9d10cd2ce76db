// Figs. 6–8: energy pumping of Section 4's double pendulum.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "compute/figure_data.hpp"
#include "io/dataset.hpp"
#include "sim/double_pendulum.hpp"
#include "study/pendulum.hpp"

namespace kneewalk::figures {

namespace {
// End of the first half cycle: the virtual telescopic pendulum of Fig. 5 (pivot to the centre of
// mass) comes to rest at the other extreme of its swing, its angle φ turning back from falling.
// The thigh alone reverses earlier, pushed by the knee. The samples' spacing bounds the error.
double half_cycle_time(const BipedParams& p, const sim::PendulumRun& run) {
  auto phi = [&](const sim::PendulumSample& s) {
    const double x = p.m2 * p.r2 * std::sin(s.th2) + p.m3 * (p.a2 * std::sin(s.th2) + p.r3 * std::sin(s.th3));
    const double z = p.m2 * p.r2 * std::cos(s.th2) + p.m3 * (p.a2 * std::cos(s.th2) + p.r3 * std::cos(s.th3));
    return std::atan2(x, z);
  };
  bool falling = false;
  for (std::size_t i = 1; i < run.samples.size(); ++i) {
    const double d = phi(run.samples[i]) - phi(run.samples[i - 1]);
    if (d < 0.0)
      falling = true;
    else if (falling)
      return run.samples[i - 1].t;
  }
  return INFINITY;
}
}  // namespace

void double_pendulum_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const KneedBiped model(spec.biped());
  const study::pendulum::Config c{.params = model.params(),
                                  .ref = spec.reference(),
                                  .theta0 = spec.number("simulation.theta0"),
                                  .t_end = spec.number("simulation.t_end"),
                                  .dt = spec.number("simulation.dt")};
  const ReferenceParams& ref = c.ref;
  const double t_end = c.t_end;
  const study::pendulum::Result result = study::pendulum::run(c);
  const sim::PendulumRun& run = result.run;
  // Energy at the end of bending (peak flexion) separates the rise from the fall.
  const double t_peak = ref.delta + (ref.Tset - ref.delta) / 2;
  double e_peak = run.energy_start, d_start = run.samples.front().pivot_to_com, d_peak = d_start;
  for (const auto& s : run.samples)
    if (s.t <= t_peak + 1e-12) e_peak = s.energy, d_peak = s.pivot_to_com;
  // "The joint is actuated during only the first half of cycle": does T_set come before the
  // pendulum reaches the other extreme? And how the cycle's gain depends on the assumed T_set.
  const double half = half_cycle_time(model.params(), run);
  nlohmann::json sensitivity = nlohmann::json::array();
  for (double tset : spec.has("sensitivity.Tset") ? spec.numbers("sensitivity.Tset") : std::vector<double>{}) {
    study::pendulum::Config cx = c;
    cx.ref.Tset = tset;
    cx.t_end = std::max(t_end, tset + 0.1);
    const sim::PendulumRun x = study::pendulum::run(cx).run;
    const double h = half_cycle_time(model.params(), x);
    sensitivity.push_back({{"Tset", tset},
                           {"energy_gain", x.energy_end - x.energy_start},
                           {"half_cycle", h},
                           {"within_first_half", tset <= h}});
  }
  nlohmann::json meta = study::pendulum::sidecar(result);
  meta.update({{"figure", spec.id()},
               {"energy_peak_flexion", e_peak},
               {"energy_rise_bending", e_peak - run.energy_start},
               {"energy_change_stretching", run.energy_at_lock - e_peak},
               {"pivot_to_com_change_bending", d_peak - d_start},
               {"half_cycle_time", half},
               {"actuated_within_first_half", ref.Tset <= half},
               {"Tset_sensitivity", sensitivity}});
  io::write_dataset(dataset_path(dir, spec.id()), study::pendulum::to_dataset(result), meta);
}

}  // namespace kneewalk::figures
