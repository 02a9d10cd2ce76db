#include "analysis/optimize.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include <nlopt.h>

namespace kneewalk::analysis {

double peak_knee_torque(const sim::Walker& w, const Vec3& s, double dt) {
  double peak = 0.0;
  sim::Sampler sampler;
  sampler.dt = dt;
  sampler.emit = [&](const sim::Sample& x) {
    if (x.phase == 1) peak = std::max(peak, std::abs(x.torque));
  };
  w.step(sim::from_section(s), 0.0, 0.0, &sampler);
  return peak;
}

namespace {

double largest_multiplier(const GaitFixedPoint& g) {
  double m = 0.0;
  for (auto z : g.fp.multipliers) m = std::max(m, std::abs(z));
  return m;
}

std::optional<GaitPoint> complete(const sim::Walker& w, GaitFixedPoint g) {
  if (!g.fp.converged) return std::nullopt;
  GaitPoint p;
  p.ref = w.reference();
  p.descriptors = describe(w.params(), g.step);
  p.multiplier = largest_multiplier(g);
  p.torque = peak_knee_torque(w, g.fp.x);
  p.gait = std::move(g);
  return p;
}

}  // namespace

std::optional<GaitPoint> gait_point(const sim::WalkerInputs& model, const Vec3& guess, int settle) {
  const sim::Walker w(model.params, model.ref, model.sim());
  return complete(w, locate_gait(w, guess, settle));
}

std::array<double, 6> constraint_values(const GaitPoint& g, const GaitLimits& lim) {
  const GaitDescriptors& d = g.descriptors;
  return {g.multiplier - lim.max_multiplier,
          g.ref.Tset + lim.settle_margin - d.step_period,
          (lim.min_clearance - d.clearance) / lim.min_clearance,
          (g.torque - lim.max_torque) / lim.max_torque,
          lim.min_speed ? (*lim.min_speed - d.speed) / *lim.min_speed : -1.0,
          g.ref.shape.empty() ? g.ref.delta + lim.min_bending - g.ref.Tset : -1.0};
}

namespace {

constexpr int kConstraints = static_cast<int>(kConstraintNames.size());
// What NLopt is given where the reference has no gait: a μ far above any gait's and every
// constraint violated, so that both solvers step back.
constexpr double kNoGaitObjective = 1.0;

// One local run's evaluations: the last point (NLopt asks for the objective and the constraints
// at the same x), and every fixed point found, the warm starts of later Newtons.
class Evaluator {
 public:
  Evaluator(const Problem& p, const GaitPoint& start, const OptimizeOptions& opt) : p_(p), opt_(opt) {
    if (p.family == Family::Eq4) {
      for (int j = 0; j < 3; ++j)
        if (p.free[j]) index_.push_back(j);
    } else {
      for (std::size_t j = 0; j <= start.ref.shape.size(); ++j) index_.push_back(static_cast<int>(j));
    }
    known_.push_back({parameters(start.ref), start.gait.fp.x});
  }

  // The free parameters of a reference: Eq4 its free components, Bezier (T_set, c_1..c_m).
  std::vector<double> parameters(const ReferenceParams& r) const {
    std::vector<double> x;
    if (p_.family == Family::Eq4) {
      const double v[3] = {r.Am, r.Tset, r.delta};
      for (int j : index_) x.push_back(v[j]);
    } else {
      x.push_back(r.Tset);
      x.insert(x.end(), r.shape.begin(), r.shape.end());
    }
    return x;
  }
  std::vector<double> lower() const { return bound(p_.lower, p_.shape_lower); }
  std::vector<double> upper() const { return bound(p_.upper, p_.shape_upper); }
  ReferenceParams reference(const double* x) const {
    ReferenceParams r = p_.model.ref;
    if (p_.family == Family::Eq4) {
      double* v[3] = {&r.Am, &r.Tset, &r.delta};
      for (std::size_t k = 0; k < index_.size(); ++k) *v[index_[k]] = x[k];
    } else {
      r.Tset = x[0];
      for (std::size_t k = 0; k < r.shape.size(); ++k) r.shape[k] = x[k + 1];
    }
    return r;
  }
  std::size_t n() const { return index_.size(); }
  int evaluations() const { return evaluations_; }

  struct Value {
    std::optional<GaitPoint> gait;
    double f = kNoGaitObjective;
    std::array<double, kConstraints> c{};
    bool has_gradient = false;
    std::vector<double> df;  // n
    std::vector<double> dc;  // kConstraints × n, row-major
  };

  const Value& at(const double* x, bool gradient) {
    const std::vector<double> key(x, x + n());
    if (key != last_x_ || !valid_) {
      last_x_ = key;
      valid_ = true;
      last_ = Value{};
      last_.gait = locate(reference(x));
      if (last_.gait) {
        last_.f = last_.gait->descriptors.specific_resistance;
        last_.c = constraint_values(*last_.gait, p_.limits);
      } else {
        last_.c.fill(1.0);
      }
    }
    if (gradient && !last_.has_gradient) differentiate(last_);
    return last_;
  }

 private:
  std::optional<GaitPoint> locate(const ReferenceParams& ref, const Vec3* guess = nullptr) {
    sim::WalkerInputs m = p_.model;
    m.ref = ref;
    const sim::Walker w(m.params, m.ref, m.sim());
    ++evaluations_;
    const std::vector<double> x = parameters(ref);
    const Vec3 start = guess ? *guess : nearest(x);
    std::optional<GaitPoint> g = complete(w, locate_gait(w, start, kSettle));
    if (g) known_.push_back({x, g->gait.fp.x});
    return g;
  }

  Vec3 nearest(const std::vector<double>& x) const {
    auto distance = [&](const Known& k) {
      double d = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i) d += (k.x[i] - x[i]) * (k.x[i] - x[i]);
      return d;
    };
    const Known* best = &known_.front();
    for (const Known& k : known_)
      if (distance(k) < distance(*best)) best = &k;
    return best->fp;
  }

  std::vector<double> bound(const std::array<double, 3>& eq4, double shape) const {
    std::vector<double> b;
    if (p_.family == Family::Eq4) {
      for (int j : index_) b.push_back(eq4[j]);
    } else {
      b.assign(n(), shape);
      b[0] = eq4[1];
    }
    return b;
  }

  // Forward differences of every figure, each Newton started from the first-order prediction of
  // the displaced fixed point where the sensitivities give it; for Eq4 μ, T, V̄ and clearance
  // then exactly (implicit-function theorem).
  void differentiate(Value& v) {
    const std::size_t nf = n();
    v.has_gradient = true;
    v.df.assign(nf, 0.0);
    v.dc.assign(kConstraints * nf, 0.0);
    if (!v.gait) return;
    const GaitPoint& g = *v.gait;
    sim::WalkerInputs m = p_.model;
    m.ref = g.ref;
    std::optional<GaitSensitivities> s;
    if (p_.family == Family::Eq4) s = gait_sensitivities(sim::Walker(m.params, m.ref, m.sim()), g.gait);
    const std::vector<double> x = parameters(g.ref), ub = upper();
    for (std::size_t k = 0; k < nf; ++k) {
      std::vector<double> xh = x;
      double h = opt_.fd_step * std::max(1.0, std::abs(x[k]));
      if (x[k] + h > ub[k]) h = -h;
      xh[k] += h;
      const int j = p_.family == Family::Eq4 ? index_[k] : -1;  // column of the sensitivities
      const Vec3 predicted = s ? Vec3(g.gait.fp.x + s->fixed_point.col(j) * h) : g.gait.fp.x;
      const std::optional<GaitPoint> gh = locate(reference(xh.data()), &predicted);
      if (!gh) continue;  // a gradient of zero: the solver's next step tells
      const double f0 = v.f;
      const std::array<double, kConstraints> c0 = v.c, ch = constraint_values(*gh, p_.limits);
      v.df[k] = (gh->descriptors.specific_resistance - f0) / h;
      for (int i = 0; i < kConstraints; ++i) v.dc[i * nf + k] = (ch[i] - c0[i]) / h;
      if (!s) continue;
      const GaitLimits& lim = p_.limits;
      v.df[k] = s->specific_resistance[j];
      v.dc[1 * nf + k] = (j == 1 ? 1.0 : 0.0) - s->step_period[j];
      v.dc[2 * nf + k] = -s->clearance[j] / lim.min_clearance;
      v.dc[4 * nf + k] = lim.min_speed ? -s->speed[j] / *lim.min_speed : 0.0;
      v.dc[5 * nf + k] = (j == 2 ? 1.0 : 0.0) - (j == 1 ? 1.0 : 0.0);
    }
  }

  static constexpr int kSettle = 30;
  struct Known {
    std::vector<double> x;
    Vec3 fp;
  };
  const Problem& p_;
  const OptimizeOptions& opt_;
  std::vector<int> index_;  // Eq4: the free components' indices in (A_m, T_set, δ)
  std::vector<Known> known_;
  std::vector<double> last_x_;
  bool valid_ = false;
  Value last_;
  int evaluations_ = 0;
};

struct Context {
  Evaluator* ev;
  const std::function<void(double)>* on_evaluation;
  std::exception_ptr error;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  try {
    const Evaluator::Value& v = c->ev->at(x, grad != nullptr);
    if (grad) std::copy(v.df.begin(), v.df.end(), grad);
    if (*c->on_evaluation) (*c->on_evaluation)(v.f);
    return v.f;
  } catch (...) {
    c->error = std::current_exception();
    std::fill(grad, grad + (grad ? n : 0), 0.0);
    return kNoGaitObjective;
  }
}

void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  try {
    const Evaluator::Value& v = c->ev->at(x, grad != nullptr);
    std::copy(v.c.begin(), v.c.end(), result);
    if (grad) std::copy(v.dc.begin(), v.dc.end(), grad);
  } catch (...) {
    c->error = std::current_exception();
    std::fill(result, result + m, 1.0);
    if (grad) std::fill(grad, grad + m * n, 0.0);
  }
}

}  // namespace

Optimum optimize(const Problem& p, Solver solver, const GaitPoint& start_gait, const OptimizeOptions& opt,
                 const std::function<void(double)>& on_evaluation) {
  Evaluator ev(p, start_gait, opt);
  const unsigned n = static_cast<unsigned>(ev.n());
  std::vector<double> x = ev.parameters(start_gait.ref), lb = ev.lower(), ub = ev.upper();
  for (unsigned k = 0; k < n; ++k) x[k] = std::clamp(x[k], lb[k], ub[k]);
  nlopt_opt o = nlopt_create(solver == Solver::Slsqp ? NLOPT_LD_SLSQP : NLOPT_LN_COBYLA, n);
  Context ctx{&ev, &on_evaluation, nullptr};
  // Feasible to 1e-8: the tightest constraint, the clearance, is accurate to about 1e-10 m of its
  // 5 mm (2e-8) at the walking tolerance. A tighter test left the choice of the returned point
  // to the last digits: SLSQP's final iterate, 1.2e-9 over, was refused for an earlier one 2e-3
  // away in A_m (NLopt returns the best feasible point).
  const std::vector<double> tol(kConstraints, 1e-8);
  nlopt_set_lower_bounds(o, lb.data());
  nlopt_set_upper_bounds(o, ub.data());
  nlopt_set_min_objective(o, objective, &ctx);
  nlopt_add_inequality_mconstraint(o, kConstraints, constraints, &ctx, tol.data());
  nlopt_set_xtol_rel(o, opt.xtol_rel);
  nlopt_set_maxeval(o, opt.max_evaluations);
  if (solver == Solver::Cobyla) {
    const std::vector<double> step(n, opt.cobyla_step);
    nlopt_set_initial_step(o, step.data());
  }
  double fmin = 0.0;
  Optimum out;
  out.solver = solver;
  out.start = start_gait.ref;
  out.result = nlopt_optimize(o, x.data(), &fmin);
  nlopt_destroy(o);
  if (ctx.error) std::rethrow_exception(ctx.error);
  const Evaluator::Value& v = ev.at(x.data(), false);
  out.best = v.gait;
  if (v.gait) out.max_violation = *std::max_element(v.c.begin(), v.c.end());
  out.evaluations = ev.evaluations();
  return out;
}

std::vector<double> fit_shape(const ReferenceParams& ref, int m, int samples) {
  // The control polygon of a smooth curve follows it: each ordinate is eq. (4) at its Greville
  // abscissa k/N (so every ordinate is ≥ 0), and the whole is scaled to eq. (4)'s peak.
  const int N = m + 3;
  std::vector<double> c(m);
  for (int k = 0; k < m; ++k) c[k] = knee_reference(ref, ref.Tset * (k + 2.0) / N).f;
  double peak = 0.0, target = 0.0;
  for (int i = 0; i <= samples; ++i) {
    const double t = ref.Tset * i / samples;
    peak = std::max(peak, bezier_reference_t(c, ref.Tset, t).f);
    target = std::max(target, knee_reference(ref, t).f);
  }
  if (peak > 0.0)
    for (double& x : c) x *= target / peak;
  return c;
}

Verification verify_gait(const sim::WalkerInputs& model, const GaitPoint& g, const GaitLimits& lim, int steps) {
  const sim::Walker w(model.params, g.ref, model.sim());
  Verification v;
  v.min_settling_margin = v.min_clearance = v.min_speed = INFINITY;
  const Vec3 fp = g.gait.fp.x;
  // Each step is walked alone from its own start, so that the torque's 1 ms samples sit at the
  // same step times as peak_knee_torque's.
  auto walk_from = [&](Vec3 s, std::vector<double>* errors) {
    for (int k = 0; k < steps; ++k) {
      double peak = 0.0;
      sim::Sampler sampler;
      sampler.dt = 1e-3;
      sampler.emit = [&](const sim::Sample& x) {
        if (x.phase == 1) peak = std::max(peak, std::abs(x.torque));
      };
      const sim::StepResult r = w.step(sim::from_section(s), 0.0, 0.0, errors ? nullptr : &sampler);
      if (r.outcome != sim::Outcome::Walked) return k;
      s = sim::to_section(r.next);
      if (errors) {
        errors->push_back((s - fp).norm());
        continue;
      }
      const GaitDescriptors d = describe(w.params(), r);
      v.min_settling_margin = std::min(v.min_settling_margin, d.step_period - g.ref.Tset);
      v.min_clearance = std::min(v.min_clearance, d.scuffed ? -1.0 : d.clearance);
      v.max_torque = std::max(v.max_torque, peak);
      v.min_speed = std::min(v.min_speed, d.speed);
      v.drift = std::max(v.drift, (s - fp).norm());
    }
    return steps;
  };
  v.steps = walk_from(fp, nullptr);
  std::vector<double> e;
  const int perturbed = walk_from(fp + Vec3::Constant(1e-4 / std::sqrt(3.0)), &e);
  const int half = steps / 2;
  if (perturbed == steps && half > 0 && e[half - 1] > 0.0)
    v.multiplier_estimate = std::pow(e[steps - 1] / e[half - 1], 1.0 / (steps - half));
  // Tolerances: the walk's integration (1e-10) against Newton's (1e-12), and for the multiplier
  // the estimate's bias from the next mode, which decays over 50 steps only as (|λ2|/|λ1|)^50.
  v.holds = v.steps == steps && perturbed == steps && v.min_settling_margin >= lim.settle_margin - 1e-6 &&
            v.min_clearance >= lim.min_clearance - 1e-6 && v.max_torque <= lim.max_torque * (1 + 1e-6) &&
            v.multiplier_estimate <= lim.max_multiplier + 5e-3 &&
            (!lim.min_speed || v.min_speed >= *lim.min_speed - 1e-6);
  return v;
}

}  // namespace kneewalk::analysis
