#include "io/progress.hpp"

#include <cstdio>

#include <unistd.h>

namespace kneewalk::io {

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)),
      total_(total),
      enabled_(!label_.empty() && ::isatty(STDERR_FILENO) == 1),  // no label: quiet (-q)
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  if (!enabled_) return;
  draw(done_.load());
  std::fputc('\n', stderr);
}

void Progress::advance(std::size_t n) {
  const std::size_t done = done_.fetch_add(n) + n;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock || (now - last_draw_ < std::chrono::milliseconds(100) && done < total_)) return;
  last_draw_ = now;
  draw(done);
}

void Progress::draw(std::size_t done) {
  constexpr int kWidth = 30;
  const double frac = total_ ? static_cast<double>(done) / total_ : 1.0;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int filled = static_cast<int>(frac * kWidth);
  std::string bar(filled, '=');
  bar.resize(kWidth, ' ');
  char eta[32] = "--";
  if (done > 0 && done < total_)
    std::snprintf(eta, sizeof eta, "%.0fs", elapsed * (1.0 - frac) / frac);
  else if (done >= total_)
    std::snprintf(eta, sizeof eta, "done in %.1fs", elapsed);
  std::fprintf(stderr, "\r%s [%s] %zu/%zu  ETA %s   ", label_.c_str(), bar.c_str(), done, total_, eta);
  std::fflush(stderr);
}

}  // namespace kneewalk::io
