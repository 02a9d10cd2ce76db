#pragma once
// Valid values, named once. A ValueDomain says what a number may be (its bounds, open or closed,
// and whether it must be whole); a field table names each
// parameter of a struct with its meaning and range. Every source of a value (command-line
// flag, TOML spec, JSON sidecar or dataset) is checked through these, so a value is accepted
// or refused with the same words wherever it comes from.
#include <cstdint>
#include <limits>
#include <span>
#include <string>

#include "model/params.hpp"
#include "model/telescopic_biped.hpp"

namespace kneewalk {

// The largest basin grids (points per axis, points in all) a spec, a flag or a call may ask for:
// beyond them a run would take days, so the request is refused up front with these numbers.
inline constexpr int kMaxBasinRes = 100000;
inline constexpr double kMaxBasinPoints = 2e7;

struct ValueDomain {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool integer = false;

  static ValueDomain positive() { return {.lo = 0.0, .lo_open = true}; }
  static ValueDomain non_negative() { return {.lo = 0.0}; }
  static ValueDomain between(double lo, double hi) { return {.lo = lo, .hi = hi}; }
  static ValueDomain count(double lo, double hi) { return {.lo = lo, .hi = hi, .integer = true}; }

  // Finite, inside the bounds and, for a count, a whole number.
  bool contains(double v) const;
  std::string describe() const;  // e.g. "a finite number > 0", "a whole number in [1, 1e+06]"
};

// Returns `value` when `r` contains it; otherwise throws ParameterError
// "invalid parameter NAME = VALUE: must be <r.describe()>" with VALUE printed as %g.
double checked(const std::string& name, double value, const ValueDomain& r);
std::int64_t checked_count(const std::string& name, double value, const ValueDomain& r);
std::string format_number(double v);  // %g: a message never prints 17 digits

template <class P>
struct Field {
  const char* name;
  double P::*member;
  const char* help;
  ValueDomain range;
};

// Table I's parameters and eq. (4)'s, in the order flags and sidecars list them.
std::span<const Field<BipedParams>> biped_fields();
std::span<const Field<ReferenceParams>> reference_fields();
// The telescopic-leg biped of Figs. 3-4 and its eq. (2) reference.
std::span<const Field<TelescopicParams>> telescopic_fields();
std::span<const Field<TelescopicReference>> telescopic_reference_fields();

}  // namespace kneewalk
