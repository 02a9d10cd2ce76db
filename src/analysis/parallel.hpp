#pragma once
// Deterministic data parallelism: work item i always produces result i, whichever thread
// runs it, so results are identical for any thread count. Items are handed out dynamically
// (an atomic counter) because walking simulations vary widely in cost.
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace kneewalk::analysis {

// The most threads a run may ask for, by -j or by the environment: beyond it thread creation
// fails (and a parallel loop with threads left unjoined would end in std::terminate).
inline constexpr unsigned kMaxThreads = 1024;
// $KNEEWALK_THREADS, read in this one place: nullopt when unset or empty; a whole number from 1
// to kMaxThreads, else std::invalid_argument naming the variable (the CLI's usage error, Python's
// ValueError).
std::optional<unsigned> env_threads();
// Threads to use: `requested` if > 0, else $KNEEWALK_THREADS, else the hardware's cores.
unsigned thread_count(int requested = 0);

// A check the calling thread of parallel_for runs after each of its items; it throws to stop
// the loop (the Python module's: a Ctrl-C waiting for the interpreter). None by default.
using InterruptCheck = void (*)();
void set_interrupt_check(InterruptCheck check);
InterruptCheck interrupt_check();

// Calls fn(i) for i in [0, n) on `threads` threads. The first exception (the interrupt check's
// among them) is rethrown once the items under way have finished.
template <class Fn>
void parallel_for(std::size_t n, unsigned threads, Fn&& fn) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const InterruptCheck check = interrupt_check();
  auto worker = [&](bool caller) {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        fn(i);
        if (caller && check) check();
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  const unsigned t = threads == 0 ? 1 : threads;
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < t && k < n; ++k) pool.emplace_back(worker, false);
  worker(true);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace kneewalk::analysis
