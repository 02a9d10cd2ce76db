#pragma once
// A study's progress (study/progress.hpp) drawn as the terminal's bars: one io::Progress per
// phase, labelled with the phase's name. A bar ends (its line finished, its time final) when
// its last unit is in, as it did when each study owned its bar, or else when the next phase
// begins or the last copy of the returned Progress goes. quiet (-q): nobody listening.
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>

#include "io/progress.hpp"
#include "study/progress.hpp"

namespace kneewalk::figures {

inline study::Progress progress_bar(bool quiet) {
  if (quiet) return {};
  struct Phase {
    std::mutex mutex;
    std::shared_ptr<io::Progress> bar;
    std::size_t units = 0, done = 0;
  };
  auto phase = std::make_shared<Phase>();
  study::Progress p;
  p.begin = [phase](const std::string& name, std::size_t units) {
    const std::lock_guard lock(phase->mutex);
    phase->bar.reset();  // the previous phase's line ends before the next one starts
    phase->bar = std::make_shared<io::Progress>(name, units);
    phase->units = units;
    phase->done = 0;
  };
  // A worker still advancing the bar keeps it alive: the last one out finishes its line.
  p.advance = [phase] {
    std::shared_ptr<io::Progress> bar;
    {
      const std::lock_guard lock(phase->mutex);
      bar = phase->bar;
      if (++phase->done == phase->units) phase->bar.reset();
    }
    if (bar) bar->advance();
  };
  return p;
}

}  // namespace kneewalk::figures
