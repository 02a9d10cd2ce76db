#include "model/params.hpp"

#include <cmath>
#include <sstream>

namespace kneewalk {

namespace {
void require(bool ok, const char* name, double value, const char* what) {
  if (ok) return;
  std::ostringstream os;
  os << "invalid parameter " << name << " = " << value << ": " << what;
  throw ParameterError(os.str());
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
  auto finite_pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  require(finite_pos(m2), "m2", m2, "must be positive");
  require(finite_pos(m3), "m3", m3, "must be positive");
  require(std::isfinite(mH) && mH >= 0.0, "mH", mH, "must be non-negative");
  require(finite_pos(a2), "a2", a2, "must be positive");
  require(finite_pos(a3), "a3", a3, "must be positive");
  require(finite_pos(l), "l", l, "must be positive");
  require(std::abs(a2 + a3 - l) <= 1e-9 * l, "l", l, "must equal a2 + a3");
  require(std::isfinite(r2) && r2 >= 0.0 && r2 <= a2, "r2", r2, "must lie on the thigh (0 <= r2 <= a2)");
  require(std::isfinite(r3) && r3 >= 0.0 && r3 <= a3, "r3", r3, "must lie on the shank (0 <= r3 <= a3)");
  require(finite_pos(R), "R", R, "must be positive");
  // The foot centre lies on the leg below the hip; above the knee (R > a3) is allowed: Section
  // 6.1 pairs R = 0.55 m with a3 = 0.45 m, and every formula uses the signed a3 − R.
  require(R < l, "R", R, "the foot centre must lie below the hip (R < l)");
  require(finite_pos(g), "g", g, "must be positive");
  if (stance_kept) {
    require(finite_pos(stance_kept->m1), "m1", stance_kept->m1, "must be positive");
    require(std::isfinite(stance_kept->r1) && stance_kept->r1 >= 0.0 && stance_kept->r1 <= l, "r1", stance_kept->r1,
            "must lie on the leg (0 <= r1 <= l)");
    require(std::isfinite(stance_kept->I) && stance_kept->I >= 0.0, "I", stance_kept->I, "must be non-negative");
  }
}

void ReferenceParams::validate() const {
  require(std::isfinite(Am) && Am >= 0.0 && Am < M_PI, "Am", Am, "must be in [0, pi)");
  require(std::isfinite(Tset) && Tset > 0.0, "Tset", Tset, "must be positive");
  require(std::isfinite(delta) && delta >= 0.0 && delta < Tset, "delta", delta,
          "must satisfy 0 <= delta < Tset");
}

BipedParams with_thigh_length(BipedParams p, double a2) {
  p.a2 = a2;
  p.a3 = p.l - a2;
  p.r2 = p.a2 / 2.0;
  p.r3 = p.a3 / 2.0;
  return p;
}

}  // namespace kneewalk
