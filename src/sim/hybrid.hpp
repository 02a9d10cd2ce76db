#pragma once
// The one shape of every hybrid system the simulator runs (the kneed walker, the telescopic
// walker, Section 4's double pendulum), and the model-agnostic machinery built on it:
//
//   HybridSystem   flow(y, dy, t)            the continuous right-hand side of a phase
//                  time_parts, flow(…, anchor), anchor_flow   optional: the split flow (FlowOf)
//                  witness_specs             the event functions, each named, with its direction
//                  witnesses(t, y)           their values, evaluated together
//                  witness(i, t, y)          optional: one of them alone (root searches)
//                  on_event(i, t, y, rec)    event handling: records it, true ends the run
//                  breaks(), at_break(...)   phase ends in time and the reset there (knee lock)
//   integrate_hybrid  integrates phase after phase with the event integrator, locating the first
//                     terminal witness on the dense output (sim/hybrid_step.hpp, with walking_step:
//                     only the translation units that run a system include the integrator)
//   WalkingSystem  a HybridSystem whose run is one step: open/refuse a step, its initial state,
//                  close (record the end of the motion), land (the heel-strike reset), sample
//   walking_step   the one step of every walker;  walk_steps  the one walk loop
//
// The systems are small views (references to the model and options), made per step; their
// witnesses and reset maps are public, so that tests can call each of them directly.
#include <algorithm>
#include <array>
#include <concepts>
#include <cstddef>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "sim/integration.hpp"

namespace kneewalk::sim {

enum class Outcome {
  Walked,                // heel strike after T_set with the swing foot ahead
  Fell,                  // stance leg past horizontal
  SteppedBack,           // the stance leg stopped and turned back
  SettlingTimeViolated,  // swing foot reached the ground ahead before T_set
  Scuffed,               // swing foot went below the ground mid-swing (when that ends a step)
  NoHeelStrike,          // no heel strike within the time limit
  IntegrationStalled,    // the integrator hit its work bound (Tolerances::max_steps) first
};
constexpr std::string_view to_string(Outcome o) {
  switch (o) {
    case Outcome::Walked: return "walked";
    case Outcome::Fell: return "fell";
    case Outcome::SteppedBack: return "stepped-back";
    case Outcome::SettlingTimeViolated: return "settling-time-violated";
    case Outcome::Scuffed: return "scuffed";
    case Outcome::NoHeelStrike: return "no-heel-strike";
    case Outcome::IntegrationStalled: return "integration-stalled";
  }
  return "unknown";
}

// Whether a swing foot that dips below the ground mid-swing ends the step. One name everywhere:
// the command line's --scuffing, the specs' `scuffing` key and the sidecars' "scuffing" field all
// spell it "ends-step" or "ignored" (Sections 6.2–6.3 ignore scuffing).
enum class Scuffing { EndsStep, Ignored };
constexpr std::string_view to_string(Scuffing s) { return s == Scuffing::EndsStep ? "ends-step" : "ignored"; }
// nullopt for any other word.
constexpr std::optional<Scuffing> scuffing_from_string(std::string_view text) {
  if (text == "ends-step") return Scuffing::EndsStep;
  if (text == "ignored") return Scuffing::Ignored;
  return std::nullopt;
}

struct SimOptions {
  Scuffing scuffing = Scuffing::EndsStep;
  double max_step_time = 4.0;  // [s]
  bool measure_work = true;    // integrate the actuator's work; Newton's inner maps skip it
  Tolerances tol;
};

// What a swing-foot touchdown means, the same for every walker: ahead of the stance foot it ends
// the step, walked unless it comes before T_set (the settling-time condition); behind it the foot
// scuffs, which ends the step only when scuffing counts. nullopt: the step goes on.
inline std::optional<Outcome> touchdown_outcome(bool ahead, double t, double Tset, const SimOptions& opt) {
  if (ahead) return t < Tset ? Outcome::SettlingTimeViolated : Outcome::Walked;
  if (opt.scuffing == Scuffing::EndsStep) return Outcome::Scuffed;
  return std::nullopt;
}

// Receives samples every `dt` seconds of global time. SampleT has fields t and step.
template <class SampleT>
struct BasicSampler {
  double dt = 0.01;
  std::function<void(const SampleT&)> emit;
  double next_t = 0.0;  // next global sample time; advanced by the simulator
  int step = 0;         // index stamped on the samples; walk() sets it
};

// Emits the samples due on the accepted piece [ta, tb] of step time, the step having started at
// global time t0: make(t) builds the sample at step time t, which is then stamped with its global
// time and step index. A sample time a rounding error before the step's start is taken at 0.
template <class SampleT, class Make>
void sample_piece(BasicSampler<SampleT>* sampler, double t0, double ta, double tb, Make&& make) {
  if (!sampler || !sampler->emit) return;
  while (sampler->next_t <= t0 + tb + 1e-12) {
    const double t = sampler->next_t - t0;
    if (t >= ta - 1e-12) {
      SampleT s = make(std::max(t, 0.0));
      s.t = sampler->next_t;
      s.step = sampler->step;
      sampler->emit(s);
    }
    sampler->next_t += sampler->dt;
  }
}

// An event function of a hybrid system: its name (for messages and tests) and the direction of
// the crossing that fires it (Down: from positive to ≤ 0).
struct WitnessSpec {
  std::string_view name;
  Crossing direction;
};

template <std::size_t N>
constexpr std::array<Crossing, N> directions(const std::array<WitnessSpec, N>& specs) {
  std::array<Crossing, N> d{};
  for (std::size_t i = 0; i < N; ++i) d[i] = specs[i].direction;
  return d;
}

template <class H>
concept HybridSystem = requires(const H& h, const typename H::State& y, typename H::State& y_out, double t, int which,
                                typename H::Record& rec) {
  { H::witness_specs.size() } -> std::convertible_to<std::size_t>;
  h.flow(y, y_out, t);
  { h.witnesses(t, y) } -> std::same_as<std::array<double, H::witness_specs.size()>>;
  { h.on_event(which, t, y, rec) } -> std::same_as<bool>;
  {h.breaks()};  // ascending phase ends, the last one the time limit
  h.at_break(t, y_out, rec);
  { h.tolerances() } -> std::convertible_to<const Tolerances&>;
};

// A hybrid system whose run is one walking step. Record holds the step result being built
// (`step`, of type Step) and whatever the events need besides.
template <class W>
concept WalkingSystem = HybridSystem<W> &&
    requires(const W& w, const typename W::Start& start, typename W::Record& rec, double t, double x_foot,
             const typename W::State& y, const SegmentEnd<typename W::State>& end) {
  { w.open(start) } -> std::same_as<typename W::Record>;  // the record at the step's start
  { w.refuse(start, rec) } -> std::same_as<bool>;         // a start that cannot step (outcome set)
  { w.initial_state(start) } -> std::same_as<typename W::State>;
  { w.sample(t, y, x_foot) } -> std::same_as<typename W::Sample>;
  w.close(start, x_foot, end, rec);  // the end of the continuous motion, whatever the outcome
  w.land(x_foot, end, rec);          // the heel-strike reset of a walked step
  { rec.step.outcome } -> std::convertible_to<Outcome>;
};

template <class Step>
struct BasicWalk {
  Outcome outcome = Outcome::Walked;  // Walked when all requested steps were walked
  std::vector<Step> steps;
  double end_time = 0.0;
};

// Walks up to n steps from `start`, each from the previous one's post-impact state and new stance
// foot; stops at the first step that fails. take_step(i, state, x_foot, t) takes step i (a walker's
// step, or one with that step's ground); its result has outcome, duration, next and x_foot_next.
template <class State, class SampleT, class TakeStep>
auto walk_steps_with(const State& start, int n, BasicSampler<SampleT>* sampler, TakeStep take_step) {
  BasicWalk<decltype(take_step(0, start, 0.0, 0.0))> out;
  State s = start;
  double x_foot = 0.0, t = 0.0;
  for (int i = 0; i < n; ++i) {
    if (sampler) sampler->step = i;
    auto r = take_step(i, s, x_foot, t);
    t += r.duration;
    out.steps.push_back(r);
    if (r.outcome != Outcome::Walked) {
      out.outcome = r.outcome;
      break;
    }
    s = r.next;
    x_foot = r.x_foot_next;
  }
  out.end_time = t;
  return out;
}

// The same walk of w's own steps.
template <class Walker, class State, class SampleT>
auto walk_steps(const Walker& w, const State& start, int n, BasicSampler<SampleT>* sampler) {
  return walk_steps_with(start, n, sampler,
                         [&](int, const State& s, double x_foot, double t) { return w.step(s, x_foot, t, sampler); });
}

}  // namespace kneewalk::sim
