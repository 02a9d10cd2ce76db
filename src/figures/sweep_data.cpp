#include "figures/sweep_data.hpp"

#include <stdexcept>

#include "analysis/sweep.hpp"
#include "io/dataset.hpp"

namespace kneewalk::figures {

void sweep_figure_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  analysis::SweepSpec s;
  const std::string name = spec.text("sweep.param");
  const auto param = analysis::parse_sweep_param(name);
  if (!param) throw std::runtime_error(spec.path() + ": sweep.param must be Am, delta or a2, not '" + name + "'");
  s.param = *param;
  s.from = spec.number("sweep.from");
  s.to = spec.number("sweep.to");
  s.step = spec.number("sweep.step", 0.01);
  s.radii = spec.has("sweep.radii") ? spec.numbers("sweep.radii") : std::vector<double>{0.45, 0.50, 0.55};
  s.base = spec.biped();
  s.ref = spec.reference();
  const std::string scuffing = spec.text("sweep.scuffing", "ends-step");
  if (scuffing != "ends-step" && scuffing != "ignored")
    throw std::runtime_error(spec.path() + ": sweep.scuffing must be \"ends-step\" or \"ignored\"");
  s.continuation.scuffing_ends_step = scuffing == "ends-step";
  s.continuation.max_steps = spec.integer("sweep.max_steps", s.continuation.max_steps);
  s.threads = opt.threads;
  const analysis::SweepResult r = analysis::run_sweep(s);
  nlohmann::json meta{{"figure", spec.id()},
                      {"study", name},
                      {"from", s.from},
                      {"to", s.to},
                      {"step", s.step},
                      {"radii", s.radii},
                      {"model", io::to_json(s.base)},
                      {"reference", io::to_json(s.ref)},
                      {"scuffing_ends_step", s.continuation.scuffing_ends_step},
                      {"max_steps", s.continuation.max_steps},
                      {"settle_tolerance", s.continuation.settle_tolerance},
                      {"continuation_start", r.grid[r.start_index]},
                      {"summary", analysis::summary_json(r)}};
  const io::Dataset table = analysis::to_dataset(r);
  // Where convergent walking starts to scuff, per radius (the paper: δ above about 0.33 s).
  const auto R = table.numbers("R"), value = table.numbers(name), scuffed = table.numbers("scuffed");
  const auto outcome = table.strings("outcome");
  nlohmann::json first_scuff = nlohmann::json::array();
  for (double radius : s.radii) {
    nlohmann::json v = nullptr;
    for (std::size_t i = 0; i < table.rows(); ++i)
      if (R[i] == radius && outcome[i] == "walked" && scuffed[i] != 0.0 && (v.is_null() || value[i] < v.get<double>()))
        v = value[i];
    first_scuff.push_back(v);
  }
  meta["first_scuffing"] = first_scuff;
  io::write_dataset(dir + "/" + spec.id() + ".csv", table, meta);
}

}  // namespace kneewalk::figures
