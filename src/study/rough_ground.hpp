#pragma once
// What the rough-ground studies (study/gsn.hpp, study/mfpt.hpp) share: the walker of their walks
// and the model as their sidecars record it.
#include <nlohmann/json_fwd.hpp>

#include "sim/walker.hpp"

namespace kneewalk::study::rough_ground {

// The walker of the rough-ground walks: they need no work integral (the trajectories are the
// same with or without it: `cmp` of the mfpt datasets).
sim::Walker walker(const sim::WalkerInputs& in);

// {"model", "reference", "scuffing"}.
nlohmann::json model_json(const sim::WalkerInputs& in);

}  // namespace kneewalk::study::rough_ground
