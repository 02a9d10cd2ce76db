// Fig. 15: basin of attraction — the three slices of Section 6.3 in one dataset.
#include <nlohmann/json.hpp>

#include "study/basin.hpp"
#include "compute/figure_data.hpp"
#include "compute/basin_spec.hpp"

namespace kneewalk::figures {

void fig15_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  study::basin::Config c;
  c.setup = basin_setup(spec);
  c.res = spec.integer("basin.res", study::basin::kDefaultSliceRes);
  c.threads = opt.threads;
  const study::basin::Result r = study::basin::run(c, opt.progress);
  study::basin::ReadingsConfig rc;
  rc.ball_directions = spec.integer("ball.directions", rc.ball_directions);
  nlohmann::json meta = study::basin::sidecar(r);
  meta["figure"] = spec.id();
  meta.update(study::basin::sidecar(study::basin::readings(rc, r, opt.progress)));
  io::write_dataset(dataset_path(dir, spec.id()), study::basin::to_dataset(r), meta);
}

}  // namespace kneewalk::figures
