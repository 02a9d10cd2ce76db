#include "study/params_json.hpp"

#include <nlohmann/json.hpp>

#include "model/fields.hpp"
#include "model/knee_table.hpp"

namespace kneewalk::study {

nlohmann::json to_json(const BipedParams& p) {
  nlohmann::json j{{"m1", p.m1()}, {"r1", p.r1()}, {"I", p.I()}};  // derived, recorded for readers
  for (const auto& f : biped_fields()) j[f.name] = p.*f.member;
  if (p.stance_kept) j["stance_leg"] = "kept, not derived from the segments";
  if (p.slope != 0.0) j["slope"] = p.slope;
  return j;
}

nlohmann::json to_json(const ReferenceParams& r) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : reference_fields()) j[f.name] = r.*f.member;
  if (!r.shape.empty()) j["bezier"] = r.shape;
  if (r.table) j["table"] = {{"t", r.table->times()}, {"angle", r.table->angles()}};
  return j;
}

}  // namespace kneewalk::study
