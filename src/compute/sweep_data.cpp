#include "compute/sweep_data.hpp"

#include <stdexcept>
#include <nlohmann/json.hpp>

#include "analysis/sweep.hpp"
#include "study/sweep.hpp"
#include "io/dataset.hpp"

namespace kneewalk::figures {

namespace {

study::sweep::Config sweep_config(const Spec& spec, const DataOptions& opt) {
  study::sweep::Config s;
  const std::string name = spec.text("sweep.param");
  const auto param = analysis::parse_sweep_param(name);
  if (!param) throw std::runtime_error(spec.path() + ": sweep.param must be Am, delta or a2, not '" + name + "'");
  s.param = *param;
  s.from = spec.number("sweep.from");
  s.to = spec.number("sweep.to");
  s.step = spec.number("sweep.step", s.step);
  if (spec.has("sweep.radii")) s.radii = spec.numbers("sweep.radii");
  s.base = spec.biped();
  s.ref = spec.reference();
  s.continuation.scuffing = *sim::scuffing_from_string(spec.text("sweep.scuffing", "ends-step"));
  s.continuation.max_steps = spec.integer("sweep.max_steps", s.continuation.max_steps);
  s.threads = opt.threads;
  return s;
}

study::sweep::TrendsConfig trends_config(const Spec& spec) {
  study::sweep::TrendsConfig t;
  if (spec.has("trends.from")) t.from = spec.number("trends.from");
  if (spec.has("trends.to")) t.to = spec.number("trends.to");
  return t;
}

// The spec's [readings] stance and scuffing: every combination of them is read.
study::sweep::ReadingsConfig readings_config(const Spec& spec) {
  study::sweep::ReadingsConfig r;
  for (const std::string& stance : spec.texts("readings.stance")) {
    if (stance != "derived" && stance != "table1")
      throw std::runtime_error(spec.path() + ": readings.stance must be \"derived\" or \"table1\"");
    r.stances.push_back(stance == "derived" ? study::sweep::Stance::Derived : study::sweep::Stance::KeptAtTable1);
  }
  for (const std::string& scuffing : spec.texts("readings.scuffing")) {
    const auto rule = sim::scuffing_from_string(scuffing);
    if (!rule) throw std::runtime_error(spec.path() + ": readings.scuffing must be \"ends-step\" or \"ignored\"");
    r.scuffings.push_back(*rule);
  }
  return r;
}

}  // namespace

void sweep_figure_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  const study::sweep::Result r = study::sweep::run(sweep_config(spec, opt), opt.progress);
  nlohmann::json meta = study::sweep::sidecar(r);
  meta["figure"] = spec.id();
  meta.update(study::sweep::sidecar(study::sweep::trends(trends_config(spec), r)));
  if (spec.has("readings"))
    meta["readings"] = study::sweep::sidecar(study::sweep::readings(readings_config(spec), r, opt.progress));
  io::write_dataset(dataset_path(dir, spec.id()), study::sweep::to_dataset(r), meta);
}

}  // namespace kneewalk::figures
