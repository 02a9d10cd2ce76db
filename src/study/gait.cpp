#include "study/gait.hpp"

#include <nlohmann/json.hpp>

namespace kneewalk::study::gait {

Result run(const Config& c) {
  const sim::Walker w(c.model.params, c.model.ref, c.model.sim());
  Result r;
  r.config = c;
  r.gait = analysis::locate_gait(w, c.guess.value_or(analysis::paper_fixed_point()), c.settle);
  if (!r.gait.fp.converged) {
    const std::string why = r.gait.failure == sim::Outcome::Walked ? "Newton did not converge"
                                                                   : std::string(sim::to_string(r.gait.failure));
    throw NoGait("no gait for these parameters: " + why, r.gait.failure);
  }
  r.descriptors = analysis::describe(c.model.params, r.gait.step);
  if (c.sensitivities) {
    r.sensitivities = analysis::gait_sensitivities(w, r.gait);
    if (!r.sensitivities) throw std::runtime_error("the step from the fixed point failed when differentiated");
  }
  if (c.control) {
    const auto lin = analysis::dfc::linearise(w, r.gait.fp.x);
    if (!lin) throw std::runtime_error("the step from the fixed point failed when differentiated");
    r.controlled_multipliers = analysis::dfc::controlled_multipliers(*lin, *c.control);
  }
  return r;
}

nlohmann::json sidecar(const Result& r) {
  const Config& c = r.config;
  nlohmann::json j = analysis::gait_json(r.gait, r.descriptors, r.sensitivities ? &*r.sensitivities : nullptr);
  if (c.control) {
    nlohmann::json moduli = nlohmann::json::array(), complex = nlohmann::json::array();
    for (auto m : r.controlled_multipliers) moduli.push_back(std::abs(m)), complex.push_back({m.real(), m.imag()});
    j["dfc"] = {{"gain", c.control->gain},
                {"state", std::string(analysis::dfc::to_string(c.control->state))},
                {"multipliers", complex},
                {"multiplier_moduli", moduli},
                {"stable", !r.controlled_multipliers.empty() && moduli[0].get<double>() < 1.0}};
  }
  return j;
}

}  // namespace kneewalk::study::gait
