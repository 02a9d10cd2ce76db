#include "model/fields.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace kneewalk {

bool ValueDomain::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return !integer || v == std::floor(v);
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string ValueDomain::describe() const {
  const std::string what = integer ? "a whole number" : "a finite number";
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return what + " in " + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (hi_open ? ")" : "]");
  if (has_lo) return what + (lo_open ? " > " : " >= ") + format_number(lo);
  if (has_hi) return what + (hi_open ? " < " : " <= ") + format_number(hi);
  return what;
}

double checked(const std::string& name, double value, const ValueDomain& r) {
  if (!r.contains(value))
    throw ParameterError("invalid parameter " + name + " = " + format_number(value) + ": must be " + r.describe());
  return value;
}

std::int64_t checked_count(const std::string& name, double value, const ValueDomain& r) {
  ValueDomain whole = r;
  whole.integer = true;
  // Counts beyond 2^53 are not exact doubles; no count here comes near.
  if (!(std::abs(whole.hi) <= 9.0e15)) whole.hi = 9.0e15;
  return static_cast<std::int64_t>(checked(name, value, whole));
}

// Bounds a walking robot of any plausible size stays inside; far beyond them the dynamics are
// fine on paper but the integrator's step sizes and tolerances lose their meaning.
constexpr double kMaxMass = 1e6, kMaxLength = 1e3;

std::span<const Field<BipedParams>> biped_fields() {
  const ValueDomain mass{.lo = 0.0, .hi = kMaxMass, .lo_open = true},
      length{.lo = 0.0, .hi = kMaxLength, .lo_open = true};
  const ValueDomain offset = ValueDomain::between(0.0, kMaxLength);
  static const Field<BipedParams> fields[] = {
      {"m2", &BipedParams::m2, "thigh mass [kg]", mass},
      {"m3", &BipedParams::m3, "shank mass [kg]", mass},
      {"mH", &BipedParams::mH, "hip mass [kg]", ValueDomain::between(0.0, kMaxMass)},
      {"a2", &BipedParams::a2, "thigh length [m]", length},
      {"a3", &BipedParams::a3, "shank length [m]", length},
      {"r2", &BipedParams::r2, "hip to thigh mass [m]", offset},
      {"r3", &BipedParams::r3, "knee to shank mass [m]", offset},
      {"l", &BipedParams::l, "leg length, must equal a2 + a3 [m]", length},
      {"R", &BipedParams::R, "foot radius [m]", length},
      {"g", &BipedParams::g, "gravity [m/s^2]", {.lo = 0.0, .hi = 1e3, .lo_open = true}},
  };
  return fields;
}

std::span<const Field<ReferenceParams>> reference_fields() {
  static const Field<ReferenceParams> fields[] = {
      {"Am",
       &ReferenceParams::Am,
       "knee flexion amplitude A_m [rad]",
       {.lo = 0.0, .hi = std::numbers::pi, .hi_open = true}},
      {"Tset", &ReferenceParams::Tset, "settling time T_set [s]", {.lo = 0.0, .hi = 1e3, .lo_open = true}},
      {"delta", &ReferenceParams::delta, "bending delay δ [s], below T_set", ValueDomain::between(0.0, 1e3)},
  };
  return fields;
}

std::span<const Field<TelescopicParams>> telescopic_fields() {
  const ValueDomain mass{.lo = 0.0, .hi = kMaxMass, .lo_open = true},
      length{.lo = 0.0, .hi = kMaxLength, .lo_open = true};
  static const Field<TelescopicParams> fields[] = {
      {"m", &TelescopicParams::m, "leg mass, one point per leg [kg]", mass},
      {"mH", &TelescopicParams::mH, "hip mass [kg]", ValueDomain::between(0.0, kMaxMass)},
      {"l", &TelescopicParams::l, "leg length [m]", length},
      {"b1", &TelescopicParams::b1, "hip to leg mass, leg straight [m], below l", length},
      {"g", &TelescopicParams::g, "gravity [m/s^2]", {.lo = 0.0, .hi = 1e3, .lo_open = true}},
  };
  return fields;
}

std::span<const Field<TelescopicReference>> telescopic_reference_fields() {
  static const Field<TelescopicReference> fields[] = {
      {"Am", &TelescopicReference::Am, "pumping amplitude of eq. (2) [m], below b1",
       ValueDomain::between(0.0, kMaxLength)},
      {"Tset", &TelescopicReference::Tset, "settling time T_set [s]", {.lo = 0.0, .hi = 1e3, .lo_open = true}},
  };
  return fields;
}

}  // namespace kneewalk
