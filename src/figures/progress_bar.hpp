#pragma once
// A study's progress (study/progress.hpp) drawn as the terminal's bars: one io::Progress per
// phase, labelled with the phase's name, finished when the next phase begins or when the last
// copy of the returned Progress goes (pass it as a temporary to end the bar with the run).
// quiet (-q): nobody listening.
#include <memory>
#include <string>

#include "io/progress.hpp"
#include "study/progress.hpp"

namespace kneewalk::figures {

inline study::Progress progress_bar(bool quiet) {
  if (quiet) return {};
  auto bar = std::make_shared<std::unique_ptr<io::Progress>>();
  study::Progress p;
  p.begin = [bar](const std::string& phase, std::size_t units) {
    bar->reset();  // the previous phase's line ends before the next one starts
    *bar = std::make_unique<io::Progress>(phase, units);
  };
  p.advance = [bar] { (*bar)->advance(); };
  return p;
}

}  // namespace kneewalk::figures
