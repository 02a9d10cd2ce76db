// The 3-D basin of attraction (make basin3d): the volume grid of `kneewalk basin --volume`.
#include "analysis/basin.hpp"
#include "analysis/parallel.hpp"
#include "figures/figure_data.hpp"
#include "figures/basin_spec.hpp"
#include "io/progress.hpp"

namespace kneewalk::figures {

void basin3d_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  const analysis::BasinSetup s = basin_setup(spec);
  const analysis::BasinModel m = analysis::make_basin_model(s);
  const analysis::BasinGrid g = analysis::basin_volume(m.gait.fp.x, spec.integer("basin.res", 41));
  const auto idx = analysis::shard_indices(g.size(), {});
  io::Progress progress("basin3d", idx.size());
  io::Dataset d(analysis::basin_columns());
  analysis::append_rows(d, g, idx,
                        analysis::classify_points(m.classifier, g, idx, analysis::thread_count(opt.threads), &progress));
  // The same meta as `kneewalk basin --volume`, so a merged cluster run renders the same way.
  io::write_dataset(dir + "/" + spec.id() + ".csv", d, analysis::basin_meta(s, m, {g}));
}

}  // namespace kneewalk::figures
