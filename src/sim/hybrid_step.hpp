#pragma once
// Running a hybrid system (sim/hybrid.hpp) with the event integrator: integrate_hybrid, phase
// after phase, and walking_step, one step of any walker. Included only where a system's run is
// instantiated (each walker's own translation units and the tests), since it brings in the
// integrator and Boost.Odeint.
#include "sim/event_integrator.hpp"
#include "sim/hybrid.hpp"

namespace kneewalk::sim {

// The witnesses of h as the event integrator reads them: all together, and one alone where h
// offers witness(i, t, y) (cheaper inside a root search; it must equal witnesses(t, y)[i]).
template <class H>
struct WitnessSet {
  const H& h;
  auto operator()(double t, const typename H::State& y) const { return h.witnesses(t, y); }
  double one(std::size_t i, double t, const typename H::State& y) const requires
      requires(const H& s, const typename H::State& x) {
    s.witness(std::size_t{0}, 0.0, x);
  }
  { return h.witness(i, t, y); }
};

// The flow of h as the steppers call it. Where h splits its right-hand side (a time-only part,
// and stages that start from an anchor: sim/dop853.hpp), so does this, and DOP853 uses it.
template <class H>
struct FlowOf {
  const H& h;
  void operator()(const typename H::State& y, typename H::State& dy, double t) const { h.flow(y, dy, t); }
};
template <class H>
requires requires(const H& s, const double* t, typename H::TimePart* out) { s.time_parts(t, out, std::size_t{1}); }
struct FlowOf<H> {
  using State = typename H::State;
  using TimePart = typename H::TimePart;
  using Anchor = typename H::Anchor;
  const H& h;
  void operator()(const State& y, State& dy, double t) const { h.flow(y, dy, t); }
  void operator()(const State& y, State& dy, double t, const TimePart& part, const Anchor& from) const {
    h.flow(y, dy, t, part, from);
  }
  void anchor_flow(const State& y, State& dy, double t, const TimePart& part, Anchor& at) const {
    h.anchor_flow(y, dy, t, part, at);
  }
  void time_parts(const double* t, TimePart* out, std::size_t n) const { h.time_parts(t, out, n); }
};

// Runs h from (0, y0): phase after phase up to each break, where at_break may reset the state,
// stopping at the first terminal event or stall. observer(ta, tb, interp) sees the dense output
// of every accepted piece (sampling).
template <HybridSystem H, class Observer>
SegmentEnd<typename H::State> integrate_hybrid(const H& h, const typename H::State& y0, typename H::Record& rec,
                                               Observer&& observer) {
  using State = typename H::State;
  return integrate_piecewise(
      FlowOf<H>{h}, y0, h.breaks(), WitnessSet<H>{h}, directions(H::witness_specs),
      [&](int which, double t, const State& y) { return h.on_event(which, t, y, rec); }, observer,
      [&](double t, State& y) { h.at_break(t, y, rec); }, h.tolerances());
}

// One step of any walker from `start`, its stance foot at x_foot, t0 the global time of its start
// (for sampling): refuse or integrate the phases until a terminal witness, type the outcome,
// close, and land when walked.
template <WalkingSystem W>
auto walking_step(const W& w, const typename W::Start& start, double x_foot, double t0,
                  BasicSampler<typename W::Sample>* sampler) {
  using State = typename W::State;
  typename W::Record rec = w.open(start);
  if (w.refuse(start, rec)) return rec.step;
  auto observer = [&](double ta, double tb, auto& interp) {
    sample_piece(sampler, t0, ta, tb, [&](double t) {
      State s;
      interp(t, s);
      return w.sample(t, s, x_foot);
    });
  };
  const SegmentEnd<State> end = integrate_hybrid(w, w.initial_state(start), rec, observer);
  if (end.stalled)
    rec.step.outcome = Outcome::IntegrationStalled;
  else if (end.event < 0)
    rec.step.outcome = Outcome::NoHeelStrike;
  rec.step.duration = end.t;
  w.close(start, x_foot, end, rec);
  if (rec.step.outcome == Outcome::Walked) w.land(x_foot, end, rec);
  return rec.step;
}

}  // namespace kneewalk::sim
