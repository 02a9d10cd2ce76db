// Fig. 4: the telescopic-leg biped walking on level ground, its swing-leg mass pumped by eq. (2).
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "compute/figure_data.hpp"
#include "compute/telescopic_config.hpp"
#include "io/dataset.hpp"
#include "study/telescopic.hpp"

namespace kneewalk::figures {

void fig04_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  study::telescopic::Config c = telescopic_config(spec);
  const auto far = spec.numbers("simulation.far_start");
  if (far.size() != 3) throw std::runtime_error(spec.path() + ": simulation.far_start needs th1, dth1, dth2");
  c.far_start = Vec3{far[0], far[1], far[2]};
  c.far_steps = spec.integer("simulation.far_steps", c.far_steps);
  c.steps = spec.integer("simulation.steps", c.steps);
  c.rate = spec.number("simulation.rate");
  c.stick_interval = spec.number("simulation.stick_interval");
  const study::telescopic::Result r = study::telescopic::run(c);
  nlohmann::json meta = study::telescopic::sidecar(r);
  meta["figure"] = spec.id();
  io::write_dataset(dataset_path(dir, spec.id()), study::telescopic::time_series(r), meta);
  io::write_dataset(dataset_path(dir, spec.id(), "_sticks"), study::telescopic::sticks(r), meta);
}

}  // namespace kneewalk::figures
