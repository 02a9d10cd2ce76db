#pragma once
// A progress bar with ETA on a terminal; silent when stderr is not a terminal (CI, pipes).
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <string>

namespace kneewalk::io {

class Progress {
 public:
  Progress(std::string label, std::size_t total);
  ~Progress();                      // finishes the line
  void advance(std::size_t n = 1);  // thread-safe
  // advance() as the callback an analysis reports to (analysis/progress.hpp); the bar outlives it.
  std::function<void()> callback() {
    return [this] { advance(); };
  }
  bool enabled() const { return enabled_; }

 private:
  void draw(std::size_t done);
  std::string label_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  bool enabled_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace kneewalk::io
