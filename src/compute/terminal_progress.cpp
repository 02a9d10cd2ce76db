#include "compute/terminal_progress.hpp"

#include <memory>
#include <mutex>

#include "io/progress.hpp"

namespace kneewalk::figures {

namespace {
// The bar of the phase under way; advance() comes from any worker thread, begin() between
// phases. The bar goes (and finishes its line) with the phase's last unit, so that what the
// front end prints next starts on a line of its own, as when each study owned its bar.
struct Bars {
  std::mutex mutex;
  std::unique_ptr<io::Progress> bar;
  std::size_t left = 0;
};
}  // namespace

study::Progress terminal_progress() {
  auto bars = std::make_shared<Bars>();
  return {[bars](const std::string& phase, std::size_t units) {
            std::lock_guard lock(bars->mutex);
            bars->bar.reset();
            bars->bar = std::make_unique<io::Progress>(phase, units);
            bars->left = units;
          },
          [bars] {
            std::lock_guard lock(bars->mutex);
            if (!bars->bar) return;
            bars->bar->advance();
            if (--bars->left == 0) bars->bar.reset();
          }};
}

}  // namespace kneewalk::figures
