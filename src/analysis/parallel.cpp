#include "analysis/parallel.hpp"

#include <cstdlib>
#include <string>

namespace kneewalk::analysis {

unsigned thread_count(int requested) {
  if (requested > 0) return static_cast<unsigned>(requested);
  if (const char* env = std::getenv("KNEEWALK_THREADS")) {
    const int n = std::atoi(env);
    if (n > 0) return static_cast<unsigned>(n);
  }
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : hw;
}

}  // namespace kneewalk::analysis
