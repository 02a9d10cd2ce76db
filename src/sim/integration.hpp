#pragma once
// What the event integrator is told and what it returns: tolerances and the method, the
// direction of a witness crossing, and the end of a segment. Light on purpose: every walker's
// header includes it, while only the translation units that integrate include
// sim/event_integrator.hpp and Boost.Odeint.
namespace kneewalk::sim {

// The dense-output stepper: Dormand–Prince 8(5,3) (sim/dop853.hpp), or Odeint's own
// Dormand–Prince 5(4), the integrator of earlier versions, kept for comparison.
enum class Method { Dop853, Dopri5 };

struct Tolerances {
  Method method = Method::Dop853;
  double abs = 1e-10;  // walking and recording; Newton's maps tighten these
  double rel = 1e-10;
  double max_dt = 0.02;  // keeps double crossings of a witness within one step unlikely
  double initial_dt = 1e-3;
  double event_time = 1e-13;  // root-finding tolerance on the event time [s]
  // Bounded work: a segment that needs more accepted steps than this, or whose step size cannot
  // be found (the steppers give up after 500 rejections in a row), or whose state stops being
  // finite, ends as stalled instead of running on. A walking step takes about 50 at 1e-10.
  int max_steps = 20000;
};

enum class Crossing { Down, Up };

// Outcome of integrate_segment: t1 was reached, or witness `event` fired at time t, or the
// integration stalled at t (see Tolerances::max_steps).
template <class State>
struct SegmentEnd {
  int event = -1;  // -1: reached the end of the segment (or stalled)
  double t = 0.0;
  State y{};
  bool stalled = false;
};

}  // namespace kneewalk::sim
