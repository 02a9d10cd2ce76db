#pragma once
// How a study tells how far it has come, without drawing anything: `begin` once per phase of
// work with the phase's name and its number of units, then `advance` once per finished unit,
// from any worker thread (so it must be thread-safe). The front end decides what to show: the
// command line draws a bar on a terminal, Python checks for Ctrl-C. Empty members: nobody is
// listening.
#include <cstddef>
#include <functional>
#include <string>

#include "analysis/progress.hpp"

namespace kneewalk::study {

struct Progress {
  std::function<void(const std::string& phase, std::size_t units)> begin;
  analysis::ProgressFn advance;

  // Announces a phase and returns the per-unit callback an analysis reports to.
  analysis::ProgressFn phase(const std::string& name, std::size_t units) const {
    if (begin) begin(name, units);
    return advance;
  }
};

}  // namespace kneewalk::study
