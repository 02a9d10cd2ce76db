#pragma once
// Model-agnostic machinery shared by the walkers (one step is integrated by integrate_piecewise):
// the typed outcome of a step, simulation options, a fixed-rate sampler fed from the dense output,
// and the loop that walks step after step.
#include <algorithm>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "sim/event_integrator.hpp"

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
  double max_step_time = 4.0;   // [s]
  bool measure_work = true;     // integrate the actuator's work; Newton's inner maps skip it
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

template <class Step>
struct BasicWalk {
  Outcome outcome = Outcome::Walked;  // Walked when all requested steps were walked
  std::vector<Step> steps;
  double end_time = 0.0;
};

// Walks up to n steps of w from `start`, each from the previous one's post-impact state and new
// stance foot; stops at the first step that fails. Step results have outcome, duration, next and
// x_foot_next.
template <class Walker, class State, class SampleT>
auto walk_steps(const Walker& w, const State& start, int n, BasicSampler<SampleT>* sampler) {
  BasicWalk<decltype(w.step(start, 0.0, 0.0, sampler))> out;
  State s = start;
  double x_foot = 0.0, t = 0.0;
  for (int i = 0; i < n; ++i) {
    if (sampler) sampler->step = i;
    auto r = w.step(s, x_foot, t, sampler);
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

}  // namespace kneewalk::sim
