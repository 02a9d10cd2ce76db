#include "study/gait.hpp"

namespace kneewalk::study::gait {

Result run(const Config& c) {
  const sim::Walker w(c.model.params, c.model.ref, c.model.sim());
  Result r;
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
  return r;
}

nlohmann::json to_json(const Result& r) {
  return analysis::gait_json(r.gait, r.descriptors, r.sensitivities ? &*r.sensitivities : nullptr);
}

}  // namespace kneewalk::study::gait
