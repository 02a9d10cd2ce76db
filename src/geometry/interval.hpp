#pragma once
// A closed interval [lo, hi] of real numbers, the one range type of the code: an axis's data
// limits, a trace's vertical extent, a set of stabilising gains, a claim's stretch of a grid.
// (The set of values an option or a parameter accepts, with open ends and whole numbers, is a
// different thing: model/fields.hpp's ValueDomain.)
namespace kneewalk {

struct Interval {
  double lo = 0.0;
  double hi = 1.0;
  double span() const { return hi - lo; }
  // x in [lo − slack, hi + slack]: a grid value computed by steps may miss an end by rounding.
  bool contains(double x, double slack = 0.0) const { return x >= lo - slack && x <= hi + slack; }
};

}  // namespace kneewalk
