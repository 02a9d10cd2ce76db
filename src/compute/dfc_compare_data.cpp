// Beyond the paper: the controlled walker against the uncontrolled one beyond the flip
// (paper/extra/dfc_compare.toml; study/dfc.hpp).
#include <nlohmann/json.hpp>

#include "compute/dfc_spec.hpp"
#include "compute/figure_data.hpp"
#include "io/dataset.hpp"
#include "study/dfc.hpp"

namespace kneewalk::figures {

void dfc_compare_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  study::dfc::CompareConfig c;
  c.base = spec.biped();
  c.ref = spec.reference();
  c.control = dfc_control(spec);
  c.steps = spec.integer("dfc.steps", c.steps);
  c.kick = spec.number("dfc.kick", c.kick);
  const study::dfc::Compare r = study::dfc::run(c);
  io::write_dataset(dataset_path(dir, spec.id()), study::dfc::to_dataset(r), study::dfc::sidecar(r));
}

}  // namespace kneewalk::figures
