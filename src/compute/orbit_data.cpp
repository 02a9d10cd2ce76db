// Beyond the paper: orbit diagrams with the Newton cascade (paper/extra/orbit_am.toml,
// orbit_delta.toml; study/bifurcation.hpp): <id>.csv (the walks' section states) and
// <id>_branches.csv (the Newton branches), the flips and ratios in the first's sidecar.
#include "compute/figure_data.hpp"

#include <nlohmann/json.hpp>
#include "io/dataset.hpp"
#include "study/bifurcation.hpp"

namespace kneewalk::figures {

void orbit_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  namespace bf = study::bifurcation;
  bf::Config c;
  const auto param = analysis::parse_sweep_param(spec.text("bifurcation.param"));
  if (!param || *param == analysis::SweepParam::A2)
    throw std::runtime_error(spec.path() + ": key 'bifurcation.param': must be Am or delta");
  c.param = *param;
  c.from = spec.number("bifurcation.from");
  c.to = spec.number("bifurcation.to");
  c.step = spec.number("bifurcation.step");
  c.radii = spec.numbers("bifurcation.radii");
  c.base = spec.biped();
  c.ref = spec.reference();
  c.scuffing =
      spec.text("bifurcation.scuffing", "ignored") == "ignored" ? sim::Scuffing::Ignored : sim::Scuffing::EndsStep;
  c.orbit.transient = spec.integer("bifurcation.transient", c.orbit.transient);
  c.orbit.record = spec.integer("bifurcation.record", c.orbit.record);
  c.branches.max_period = spec.integer("bifurcation.max_period", c.branches.max_period);
  c.threads = opt.threads;
  const bf::Result r = bf::run(c);
  const nlohmann::json sidecar = bf::sidecar(r);
  io::write_dataset(dataset_path(dir, spec.id(), "_branches"), bf::to_branch_dataset(r), sidecar);
  io::write_dataset(dataset_path(dir, spec.id()), bf::to_orbit_dataset(r), sidecar);
}

}  // namespace kneewalk::figures
