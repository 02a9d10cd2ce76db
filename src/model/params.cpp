#include "model/params.hpp"

#include <cmath>
#include <numbers>

#include "model/fields.hpp"
#include "model/knee_table.hpp"

namespace kneewalk {

namespace {
void require(bool ok, const char* name, double value, const char* what) {
  if (ok) return;
  throw ParameterError("invalid parameter " + std::string(name) + " = " + format_number(value) + ": " + what);
}
}  // namespace

double BipedParams::I() const {
  if (stance_kept) return stance_kept->I;
  const double r = segments_r1();
  const double d2 = (a3 + a2 - r2) - r;
  const double d3 = (a3 - r3) - r;
  return m2 * d2 * d2 + m3 * d3 * d3;
}

void BipedParams::validate() const {
  for (const auto& f : biped_fields()) checked(f.name, this->*f.member, f.range);
  require(std::abs(a2 + a3 - l) <= 1e-9 * l, "l", l, "must equal a2 + a3");
  require(r2 <= a2, "r2", r2, "must lie on the thigh (0 <= r2 <= a2)");
  require(r3 <= a3, "r3", r3, "must lie on the shank (0 <= r3 <= a3)");
  // The foot centre lies on the leg below the hip; above the knee (R > a3) is allowed: Section
  // 6.1 pairs R = 0.55 m with a3 = 0.45 m, and every formula uses the signed a3 − R.
  require(R < l, "R", R, "the foot centre must lie below the hip (R < l)");
  require(std::isfinite(slope) && std::abs(slope) <= 0.5, "slope", slope, "must lie in [-0.5, 0.5] rad");
  if (stance_kept) {
    checked("m1", stance_kept->m1, {.lo = 0.0, .hi = 2e6, .lo_open = true});
    checked("I", stance_kept->I, ValueDomain::between(0.0, 1e12));
    require(std::isfinite(stance_kept->r1) && stance_kept->r1 >= 0.0 && stance_kept->r1 <= l, "r1", stance_kept->r1,
            "must lie on the leg (0 <= r1 <= l)");
  }
}

void ReferenceParams::validate() const {
  for (const auto& f : reference_fields()) checked(f.name, this->*f.member, f.range);
  require(delta < Tset, "delta", delta, "must satisfy 0 <= delta < Tset");
  if (table) {
    require(delta == 0.0, "delta", delta, "must be 0 with a knee table (it starts at t = 0)");
    require(shape.empty(), "shape", static_cast<double>(shape.size()), "must be empty with a knee table");
    require(Tset == table->period(), "Tset", Tset, "must equal the knee table's period (its last sample's time)");
    return;
  }
  if (shape.empty()) return;
  require(delta == 0.0, "delta", delta, "must be 0 with a Bezier flexion (it starts at t = 0)");
  require(shape.size() <= 12, "shape", static_cast<double>(shape.size()), "must hold at most 12 ordinates");
  for (double c : shape)
    require(std::isfinite(c) && std::abs(c) <= std::numbers::pi, "shape", c, "must hold ordinates in [-pi, pi]");
}

BipedParams with_thigh_length(BipedParams p, double a2) {
  p.a2 = a2;
  p.a3 = p.l - a2;
  p.r2 = p.a2 / 2.0;
  p.r3 = p.a3 / 2.0;
  return p;
}

}  // namespace kneewalk
