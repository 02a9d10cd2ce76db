// Beyond the paper: walking speed against the foot radius (paper/extra/speed_radius.toml;
// study/speed_radius.hpp).
#include <nlohmann/json.hpp>

#include "compute/figure_data.hpp"
#include "io/dataset.hpp"
#include "study/speed_radius.hpp"

namespace kneewalk::figures {

void speed_radius_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  study::speed_radius::Config c;
  c.model.params = spec.biped();
  c.model.ref = spec.reference();
  c.from = spec.number("speed_radius.from", c.from);
  c.to = spec.number("speed_radius.to", c.to);
  c.step = spec.number("speed_radius.step", c.step);
  const study::speed_radius::Result r = study::speed_radius::run(c);
  io::write_dataset(dataset_path(dir, spec.id()), study::speed_radius::to_dataset(r), study::speed_radius::sidecar(r));
}

}  // namespace kneewalk::figures
