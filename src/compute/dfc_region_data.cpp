// Beyond the paper: the (A_m, K) stability region of the delayed-feedback-controlled gait
// (paper/extra/dfc_region.toml; study/dfc.hpp).
#include <nlohmann/json.hpp>

#include "compute/dfc_spec.hpp"
#include "compute/figure_data.hpp"
#include "io/dataset.hpp"
#include "study/dfc.hpp"

namespace kneewalk::figures {

void dfc_region_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  study::dfc::RegionConfig c;
  c.base = spec.biped();
  c.ref = spec.reference();
  c.control = dfc_control(spec);
  c.am_from = spec.number("dfc.Am_from", c.am_from);
  c.am_to = spec.number("dfc.Am_to", c.am_to);
  c.am_step = spec.number("dfc.Am_step", c.am_step);
  c.k_from = spec.number("dfc.K_from", c.k_from);
  c.k_to = spec.number("dfc.K_to", c.k_to);
  c.k_samples = spec.integer("dfc.K_samples", c.k_samples);
  const study::dfc::Region r = study::dfc::run(c);
  io::write_dataset(dataset_path(dir, spec.id()), study::dfc::to_dataset(r), study::dfc::sidecar(r));
}

}  // namespace kneewalk::figures
