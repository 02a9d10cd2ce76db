#pragma once
// The spec's [dfc] control (paper/extra/dfc_*.toml): gain, fed-back state, clamp.
#include "analysis/dfc.hpp"
#include "spec/spec.hpp"

namespace kneewalk::figures {

inline analysis::dfc::Control dfc_control(const Spec& spec) {
  analysis::dfc::Control c;
  c.gain = spec.number("dfc.gain", c.gain);
  c.state = *analysis::dfc::parse_feedback(spec.text("dfc.state", "th1"));  // the schema checked the name
  c.max_change = spec.number("dfc.max_change", c.max_change);
  return c;
}

}  // namespace kneewalk::figures
