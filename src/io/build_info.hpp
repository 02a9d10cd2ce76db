#pragma once
// What a build records in every output's provenance. Defined in one generated file
// (build_info.cpp.in), so a new commit recompiles that file alone, not every translation unit.
namespace kneewalk::build {
const char* commit();      // `git describe` at configure time, or -DKNEEWALK_COMMIT=... to pin it
const char* version();     // the project's version
const char* source_dir();  // the source tree this build was configured from (default specs, claims)
}  // namespace kneewalk::build
