#pragma once
// One lookup for every half of the registry: the id, or an error naming it and the known ones.
#include <map>
#include <stdexcept>
#include <string>

namespace kneewalk::pipeline {

template <class Stage>
const Stage& find_stage(const std::map<std::string, Stage>& stages, const std::string& id) {
  if (const auto it = stages.find(id); it != stages.end()) return it->second;
  std::string known;
  for (const auto& [k, v] : stages) known += (known.empty() ? "" : ", ") + k;
  throw std::runtime_error("unknown figure '" + id + "' (known: " + known + ")");
}

}  // namespace kneewalk::pipeline
