#include "analysis/parallel.hpp"

#include <charconv>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

namespace kneewalk::analysis {

std::optional<unsigned> env_threads() {
  const char* env = std::getenv("KNEEWALK_THREADS");
  if (!env || !*env) return std::nullopt;
  const std::string_view text(env);
  unsigned n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (ec != std::errc{} || end != text.data() + text.size() || n < 1 || n > kMaxThreads)
    throw std::invalid_argument("KNEEWALK_THREADS=" + std::string(text) +
                                ": expected a whole number of threads from 1 to " + std::to_string(kMaxThreads));
  return n;
}

namespace {
std::atomic<InterruptCheck> g_interrupt_check{nullptr};
}  // namespace

void set_interrupt_check(InterruptCheck check) { g_interrupt_check.store(check); }
InterruptCheck interrupt_check() { return g_interrupt_check.load(); }

unsigned thread_count(int requested) {
  if (requested > 0) return static_cast<unsigned>(requested);
  if (const std::optional<unsigned> n = env_threads()) return *n;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : hw;
}

}  // namespace kneewalk::analysis
