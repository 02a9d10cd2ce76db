#pragma once
// Model-agnostic machinery for hybrid systems: integrate a smooth flow with a Boost.Odeint
// dense-output stepper, watch witness functions, and locate their zero crossings on the dense
// output (not at step granularity) by bracketing root finding.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

// Odeint's Dormand–Prince 5(4) and its dense output only (the umbrella header costs every
// including translation unit seconds of parsing).
#include <boost/numeric/odeint/stepper/generation/make_dense_output.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_dense_output_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation/generation_runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "sim/dop853.hpp"
#include "sim/integration.hpp"

namespace kneewalk::sim {

// Illinois variant of regula falsi: keeps a bracket, converges superlinearly.
template <class F>
double find_root(F&& g, double a, double b, double ga, double gb, double tol) {
  int side = 0;
  for (int it = 0; it < 200 && b - a > tol; ++it) {
    double c = (a * gb - b * ga) / (gb - ga);
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    const double gc = g(c);
    if (gc == 0.0) return c;
    if ((gc > 0.0) == (gb > 0.0)) {
      b = c;
      gb = gc;
      if (side == 1) ga *= 0.5;
      side = 1;
    } else {
      a = c;
      ga = gc;
      if (side == -1) gb *= 0.5;
      side = -1;
    }
  }
  return 0.5 * (a + b);
}

// Witness i alone at (t, y): witness.one(i, t, y) where the witness set offers it (a root search
// brackets one witness, and some cost a dynamics evaluation each), else the whole set's i-th.
template <class Witness, class State>
double witness_component(const Witness& witness, std::size_t i, double t, const State& y) {
  if constexpr (requires { witness.one(i, t, y); })
    return witness.one(i, t, y);
  else
    return witness(t, y)[i];
}

// Integrates sys from (t0, y) toward t1. witness(t, y) returns NW values; a crossing of witness i
// in direction dirs[i] is reported to on_event(i, t, y), which returns true to stop the segment
// there. observer(t_from, t_to, interp) sees every accepted piece of trajectory up to the stop,
// with interp(t, y_out) evaluating the dense output on it.
template <class State, class Stepper, class System, std::size_t NW, class Witness, class OnEvent, class Observer>
SegmentEnd<State> integrate_segment_with(Stepper& stepper, System&& sys, const State& y0, double t0, double t1,
                                         Witness&& witness, const std::array<Crossing, NW>& dirs, OnEvent&& on_event,
                                         Observer&& observer, const Tolerances& tol) {
  namespace odeint = boost::numeric::odeint;
  stepper.initialize(y0, t0, std::min(tol.initial_dt, t1 - t0));
  if constexpr (requires { stepper.set_time_limit(t1); }) stepper.set_time_limit(t1);
  auto interp = [&stepper](double t, State& out) { stepper.calc_state(t, out); };

  std::array<double, NW> w_old = witness(t0, y0);
  double t_old = t0;
  State y = y0;
  for (int steps = 0; t_old < t1; ++steps) {
    if (steps == tol.max_steps) return {-1, t_old, y, true};
    double tb = 0.0;
    try {
      tb = stepper.do_step(sys).second;
    } catch (const odeint::step_adjustment_error&) {
      return {-1, t_old, y, true};
    }
    const double t_new = std::min(tb, t1);
    State y_new;
    if (t_new == tb)
      y_new = stepper.current_state();
    else
      interp(t_new, y_new);
    if (!std::all_of(y_new.begin(), y_new.end(), [](double v) { return std::isfinite(v); }))
      return {-1, t_old, y, true};
    const std::array<double, NW> w_new = witness(t_new, y_new);

    // Earliest crossing in this step; non-terminal events are passed on and the search resumes.
    double t_from = t_old, t_seen = t_old;
    std::array<double, NW> w_from = w_old;
    // The earliest crossing between (ta, wa) and (tb, wb), witness `skip` aside: (index, time).
    auto earliest = [&](double ta, const std::array<double, NW>& wa, double tb, const std::array<double, NW>& wb,
                        int skip) {
      int first = -1;
      double t_hit = tb;
      for (std::size_t i = 0; i < NW; ++i) {
        if (static_cast<int>(i) == skip) continue;
        const bool crossed = dirs[i] == Crossing::Down ? (wa[i] > 0.0 && wb[i] <= 0.0) : (wa[i] < 0.0 && wb[i] >= 0.0);
        if (!crossed) continue;
        auto gi = [&](double t) {
          State s;
          interp(t, s);
          return witness_component(witness, i, t, s);
        };
        const double tr = find_root(gi, ta, tb, wa[i], wb[i], tol.event_time);
        if (first < 0 || tr < t_hit) {
          first = static_cast<int>(i);
          t_hit = tr;
        }
      }
      return std::pair<int, double>{first, t_hit};
    };
    for (;;) {
      auto [first, t_hit] = earliest(t_from, w_from, t_new, w_new, -1);
      if (first < 0) break;
      // A witness that crosses and crosses back within one step shows no change over it, but
      // does at an event between (a scuff is caught at the clearance's minimum, the dip event):
      // look again before each event found until none comes earlier.
      for (std::size_t k = 0; k < NW; ++k) {
        State y_hit;
        interp(t_hit, y_hit);
        const auto [e, te] = earliest(t_from, w_from, t_hit, witness(t_hit, y_hit), first);
        if (e < 0 || !(te < t_hit)) break;
        first = e;
        t_hit = te;
      }
      State y_hit;
      interp(t_hit, y_hit);
      observer(t_seen, t_hit, interp);
      t_seen = t_hit;
      if (on_event(first, t_hit, y_hit)) return {first, t_hit, y_hit};
      // Resume just past the event: re-evaluate the witnesses there so it is not seen twice.
      t_from = std::min(t_hit + tol.event_time, t_new);
      State y_from;
      interp(t_from, y_from);
      w_from = witness(t_from, y_from);
      w_from[first] = dirs[first] == Crossing::Down ? std::min(w_from[first], 0.0) : std::max(w_from[first], 0.0);
    }
    observer(t_seen, t_new, interp);
    t_old = t_new;
    w_old = w_new;
    y = y_new;
  }
  return {-1, t1, y};
}

template <class State, class System, std::size_t NW, class Witness, class OnEvent, class Observer>
SegmentEnd<State> integrate_segment(System&& sys, const State& y0, double t0, double t1, Witness&& witness,
                                    const std::array<Crossing, NW>& dirs, OnEvent&& on_event, Observer&& observer,
                                    const Tolerances& tol) {
  namespace odeint = boost::numeric::odeint;
  if (tol.method == Method::Dop853) {
    Dop853DenseOutput<State, detail::AnchorOf<System>> stepper(tol.abs, tol.rel, tol.max_dt);
    return integrate_segment_with(stepper, sys, y0, t0, t1, witness, dirs, on_event, observer, tol);
  }
  auto stepper = odeint::make_dense_output(tol.abs, tol.rel, tol.max_dt, odeint::runge_kutta_dopri5<State>());
  return integrate_segment_with(stepper, sys, y0, t0, t1, witness, dirs, on_event, observer, tol);
}

// Integrates from (0, y0) in pieces ending at `breaks` (ascending, the last one the time limit),
// so that no stepper step straddles a kink in the flow's time dependence, and stops at the first
// terminal event or stall (as integrate_segment). at_break(t, y) sees the state at each break reached
// without one and may reset it there (an interior impact such as the knee lock). Event -1: the
// last break was reached.
template <class State, class Flow, class Breaks, std::size_t NW, class Witness, class OnEvent, class Observer,
          class AtBreak>
SegmentEnd<State> integrate_piecewise(Flow&& flow, const State& y0, const Breaks& breaks, Witness&& witness,
                                      const std::array<Crossing, NW>& dirs, OnEvent&& on_event, Observer&& observer,
                                      AtBreak&& at_break, const Tolerances& tol) {
  SegmentEnd<State> end{-1, 0.0, y0};
  for (const double t_end : breaks) {
    if (t_end <= end.t) continue;
    end = integrate_segment(flow, end.y, end.t, t_end, witness, dirs, on_event, observer, tol);
    if (end.event >= 0 || end.stalled) break;
    at_break(t_end, end.y);
  }
  return end;
}

}  // namespace kneewalk::sim
