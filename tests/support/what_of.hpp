#pragma once
// The message of the exception a callable throws, or "" when it throws none: for tests that
// check what an error says, not only that it happens.
#include <exception>
#include <string>

namespace kneewalk::test_support {

template <class F>
std::string what_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace kneewalk::test_support
