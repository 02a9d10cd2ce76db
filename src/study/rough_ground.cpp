#include "study/rough_ground.hpp"

#include <nlohmann/json.hpp>

#include "study/params_json.hpp"

namespace kneewalk::study::rough_ground {

sim::Walker walker(const sim::WalkerInputs& in) {
  sim::SimOptions o = in.sim();
  o.measure_work = false;
  return sim::Walker(in.params, in.ref, o);
}

nlohmann::json model_json(const sim::WalkerInputs& in) {
  return {{"model", to_json(in.params)}, {"reference", to_json(in.ref)}, {"scuffing", sim::to_string(in.scuffing)}};
}

}  // namespace kneewalk::study::rough_ground
