#pragma once
// Axis tick positions on round numbers and their labels.
#include <string>
#include <vector>

namespace kneewalk::plot {

// At most max_ticks (values below 2 count as 2) tick values inside [lo, hi]
// (either order), spaced by the finest step of the form {1, 2, 5} x 10^k for
// which no more than max_ticks multiples fall inside. Values are computed as integer multiples so that 0.3 is the
// double nearest 0.3, not 3 * 0.1. Empty for non-finite input; {lo} when lo == hi.
std::vector<double> nice_ticks(double lo, double hi, int max_ticks);

struct TickLabels {
  std::vector<std::string> text;  // one per tick, Pango markup
  std::string multiplier;         // e.g. "×10<sup>−5</sup>" for the whole axis; empty if none
};

// Labels for a set of ticks: one common number of decimals, the fewest that
// represent every tick (so 0.30000000000000004 prints "0.3"), U+2212 for
// minus, no "-0". Very large or very small magnitudes print mantissas and
// one multiplier for the axis, as journals do, instead of long labels.
TickLabels format_ticks(const std::vector<double>& ticks);

}  // namespace kneewalk::plot
