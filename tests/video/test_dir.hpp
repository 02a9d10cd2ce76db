#pragma once
// The video tests' scratch directories (tests/support/temp_dir.hpp).
#include "temp_dir.hpp"

namespace kneewalk::video::testing {
using kneewalk::test_support::TempDir;
}  // namespace kneewalk::video::testing
