// Beyond the paper: the basin of the controlled gait on Fig. 15's slice (b)
// (paper/extra/dfc_basin.toml; study::dfc::run of a BasinConfig): its three panels from the spec's
// [basin] rules and resolution and its [dfc] control and Am_beyond.
#include <nlohmann/json.hpp>

#include "compute/basin_spec.hpp"
#include "compute/dfc_spec.hpp"
#include "compute/figure_data.hpp"
#include "io/dataset.hpp"
#include "study/basin.hpp"
#include "study/dfc.hpp"

namespace kneewalk::figures {

void dfc_basin_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  study::dfc::BasinConfig c;
  c.setup = basin_setup(spec);
  c.control = dfc_control(spec);
  c.am_beyond = spec.number("dfc.Am_beyond", c.am_beyond);
  c.res = spec.integer("basin.res", study::basin::kDefaultSliceRes);
  c.threads = opt.threads;
  const study::dfc::Basin b = study::dfc::run(c);
  nlohmann::json meta = study::dfc::sidecar(b);
  meta["figure"] = spec.id();
  io::write_dataset(dataset_path(dir, spec.id()), study::dfc::to_dataset(b), meta);
}

}  // namespace kneewalk::figures
