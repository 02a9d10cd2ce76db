// The 3-D basin of attraction (make basin3d): the volume grid of `kneewalk basin --volume`.
#include <nlohmann/json.hpp>

#include "analysis/basin.hpp"
#include "study/basin.hpp"
#include "compute/figure_data.hpp"
#include "compute/basin_spec.hpp"

namespace kneewalk::figures {

void basin3d_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  study::basin::Config c;
  c.setup = basin_setup(spec);
  c.volume = true;
  c.res = spec.integer("basin.res", study::basin::kDefaultVolumeRes);
  c.threads = opt.threads;
  const study::basin::Result r = study::basin::run(c, opt.progress);
  // The same meta as `kneewalk basin --volume`, so a merged cluster run renders the same way.
  io::write_dataset(dataset_path(dir, spec.id()), study::basin::to_dataset(r), study::basin::sidecar(r));
}

}  // namespace kneewalk::figures
