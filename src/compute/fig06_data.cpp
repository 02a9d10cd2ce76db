// Figs. 6–8: energy pumping of Section 4's double pendulum.
#include <nlohmann/json.hpp>

#include "compute/figure_data.hpp"
#include "io/dataset.hpp"
#include "study/pendulum.hpp"

namespace kneewalk::figures {

void double_pendulum_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const KneedBiped model(spec.biped());
  const study::pendulum::Config c{.params = model.params(),
                                  .ref = spec.reference(),
                                  .theta0 = spec.number("simulation.theta0"),
                                  .t_end = spec.number("simulation.t_end"),
                                  .dt = spec.number("simulation.dt")};
  const study::pendulum::Result result = study::pendulum::run(c);
  const study::pendulum::EnergyReadingsConfig rc{
      .sensitivity_Tset = spec.has("sensitivity.Tset") ? spec.numbers("sensitivity.Tset") : std::vector<double>{}};
  nlohmann::json meta = study::pendulum::sidecar(result);
  meta["figure"] = spec.id();
  meta.update(study::pendulum::sidecar(study::pendulum::energy_readings(rc, result)));
  io::write_dataset(dataset_path(dir, spec.id()), study::pendulum::to_dataset(result), meta);
}

}  // namespace kneewalk::figures
