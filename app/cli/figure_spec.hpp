#pragma once
// What both halves of the figure pipeline's commands share: finding and loading a spec, and
// recording a stage's wall time for the report.
#include <chrono>
#include <string>

#include "spec/spec.hpp"

namespace kneewalk::cli {

// The project's paper/specs/<id>.toml, else paper/extra/<id>.toml (cli/paths.hpp: found from
// any working directory); `path` (when given, relative to the working directory) wins. Throws
// when the file's id is not `id`.
figures::Spec load_figure_spec(const std::string& id, const std::string& path, bool ci);

// <path> = {"<key>": seconds} (plus "profile": "ci" when the spec's [ci] reductions applied),
// written beside the stage's outputs, never into its inputs.
void record_time(const std::string& path, const char* key, std::chrono::steady_clock::time_point t0,
                 const figures::Spec& spec);

}  // namespace kneewalk::cli
