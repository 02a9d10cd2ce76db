// Figs. 10 and 11: the steady gait, recorded on the dense output after a long transient
// (study/steady_gait.hpp): Fig. 10 its time series, Fig. 11 its poses.
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "compute/figure_data.hpp"
#include "io/dataset.hpp"
#include "study/steady_gait.hpp"

namespace kneewalk::figures {

namespace {

study::steady_gait::Config config_of(const Spec& spec) {
  study::steady_gait::Config c;
  c.params = spec.biped();
  c.ref = spec.reference();
  const auto v = spec.numbers("simulation.init");
  if (v.size() != 3) throw std::runtime_error(spec.path() + ": simulation.init needs th1, dth1, dth2");
  c.init = {v[0], v[1], v[2]};
  const auto window = spec.numbers("simulation.window");
  c.t_from = window.at(0);
  c.t_end = window.at(1);
  c.rate = spec.number("simulation.rate");
  if (spec.has("section51"))
    c.section51 = study::steady_gait::Section51Config{.Tset = spec.number("section51.Tset"),
                                                      .steps = spec.integer("section51.steps", 20)};
  return c;
}

nlohmann::json sidecar(const Spec& spec, const study::steady_gait::Result& r) {
  nlohmann::json meta = study::steady_gait::sidecar(r);
  meta["figure"] = spec.id();
  return meta;
}

}  // namespace

void fig10_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const study::steady_gait::Result r = study::steady_gait::run(config_of(spec));
  io::write_dataset(dataset_path(dir, spec.id()), study::steady_gait::time_series(r), sidecar(spec, r));
}

void fig11_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const study::steady_gait::Result r = study::steady_gait::run(config_of(spec));
  io::write_dataset(dataset_path(dir, spec.id()), study::steady_gait::poses(r), sidecar(spec, r));
}

}  // namespace kneewalk::figures
