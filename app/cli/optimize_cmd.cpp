// `kneewalk optimize`: the knee reference of least specific resistance (study::optimize).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "model/fields.hpp"
#include "study/optimize.hpp"

namespace kneewalk::cli {

namespace {

struct OptimizeArgs {
  study::optimize::Config config;
  std::string family = "eq4";
  std::string objective = "specific-resistance";
  std::optional<double> min_speed;
  std::vector<std::string> fix;
  std::string pareto;
  bool json = false;
  bool quiet = false;
  std::string out;
};

// The objective evaluations as they are done, on a terminal: "optimize: 133 evaluations (budget
// 1600), 4.2 s". The solvers stop when they converge, mostly long before the budget, which is
// only their ceiling (a bar filling toward it would stop a twelfth of the way).
class EvaluationCount {
 public:
  explicit EvaluationCount(std::size_t budget)
      : budget_(budget), enabled_(::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}
  ~EvaluationCount() {
    if (!enabled_) return;
    draw(done_.load());
    std::fputc('\n', stderr);
  }
  EvaluationCount(const EvaluationCount&) = delete;
  EvaluationCount& operator=(const EvaluationCount&) = delete;
  void advance() {  // any thread
    const std::size_t n = ++done_;
    if (!enabled_) return;
    std::unique_lock lock(mutex_, std::try_to_lock);
    const auto now = std::chrono::steady_clock::now();
    if (!lock || now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    draw(n);
  }

 private:
  void draw(std::size_t n) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\roptimize: %zu evaluations (budget %zu), %.1f s   ", n, budget_, s);
    std::fflush(stderr);
  }
  std::size_t budget_;
  bool enabled_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_{};
};

// The study's evaluations as an EvaluationCount, made when the study announces its budget.
study::Progress counted(std::optional<EvaluationCount>& count) {
  return {[&count](const std::string&, std::size_t budget) { count.emplace(budget); }, [&count] { count->advance(); }};
}

std::vector<double> parse_speeds(const std::string& text) {
  std::vector<double> out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v) || !(v > 0.0))
      throw CLI::ValidationError("--pareto", "expected comma-separated positive speeds, got '" + text + "'");
    out.push_back(v);
  }
  return out;
}

void print_gait(std::FILE* f, const char* label, const analysis::GaitPoint& g, const analysis::GaitLimits& lim) {
  const analysis::GaitDescriptors& d = g.descriptors;
  if (g.ref.shape.empty()) {
    std::fprintf(f, "%s: Am = %.5f rad, Tset = %.5f s, delta = %.5f s\n", label, g.ref.Am, g.ref.Tset, g.ref.delta);
  } else {
    std::fprintf(f, "%s: Tset = %.5f s, Bezier ordinates [rad] =", label, g.ref.Tset);
    for (double c : g.ref.shape) std::fprintf(f, " %.5f", c);
    std::fprintf(f, "\n");
  }
  std::fprintf(f, "  specific resistance = %.6f, V = %.5f m/s, T = %.5f s, |multipliers| =", d.specific_resistance,
               d.speed, d.step_period);
  for (auto z : g.gait.fp.multipliers) std::fprintf(f, " %.4f", std::abs(z));
  std::fprintf(f, "\n  clearance = %.5f m, peak |u_K| (t <= Tset) = %.4f N m\n", d.clearance, g.torque);
  std::fprintf(f, "  constraints (<= 0):");
  const auto c = analysis::constraint_values(g, lim);
  for (std::size_t i = 0; i < c.size(); ++i) std::fprintf(f, " %s %.3g", analysis::kConstraintNames[i], c[i]);
  std::fprintf(f, "\n");
}

void print_result(std::FILE* f, const OptimizeArgs& a, const study::optimize::Result& r);

// "no feasible reference from 4 starts: the closest optimum (COBYLA, start 2) violates the torque
// limit (constraint 0.31 > 0)": the limit to relax, or the starts to add. The constraint is the
// summary's "constraints (<= 0)" value, its worst one.
std::string why_infeasible(const OptimizeArgs& a, const study::optimize::Result& r) {
  const std::string what =
      "no feasible reference from " + std::to_string(a.config.starts) + (a.config.starts == 1 ? " start" : " starts");
  const study::optimize::Run* closest = nullptr;
  for (const study::optimize::Run& run : r.runs)
    if (run.optimum.best && (!closest || run.optimum.max_violation < closest->optimum.max_violation)) closest = &run;
  if (!closest) return what + ": no start has a gait";
  const auto values = analysis::constraint_values(*closest->optimum.best, a.config.limits);
  const auto worst = static_cast<std::size_t>(std::max_element(values.begin(), values.end()) - values.begin());
  return what + ": the closest optimum (" + analysis::to_string(closest->solver) + ", start " +
         std::to_string(closest->start) + ") violates the " + analysis::kConstraintNames[worst] +
         " limit (constraint " + format_number(values[worst]) + " > 0)";
}

void run(OptimizeArgs a) {
  check_out(a.out, Output::Result, a.json);
  if (a.family == "spline") a.config.family = analysis::Family::Bezier;
  if (!a.fix.empty() && a.config.family != analysis::Family::Eq4)
    throw CLI::ValidationError("--fix", "holds eq. (4) parameters; it needs --family eq4");
  if (a.min_speed) a.config.limits.min_speed = a.min_speed;
  for (const std::string& name : a.fix) a.config.free[name == "Am" ? 0 : name == "Tset" ? 1 : 2] = false;
  if (!a.pareto.empty()) a.config.pareto_speeds = parse_speeds(a.pareto);
  std::optional<EvaluationCount> count;
  const study::optimize::Result r = study::optimize::run(a.config, a.quiet ? study::Progress{} : counted(count));
  count.reset();
  if (a.json)
    emit(a.out, study::optimize::sidecar(r).dump(2) + "\n");
  else
    emit(a.out, printed([&](std::FILE* f) { print_result(f, a, r); }));
  record_run_time(a.out, r.seconds);
  // An infeasible run is still worth reading (its runs' violations say which limit bit), so its
  // results are written first; the exit status says no reference met the limits.
  if (r.slsqp.run < 0 && r.cobyla.run < 0) throw std::runtime_error(why_infeasible(a, r));
}

void print_result(std::FILE* f, const OptimizeArgs& a, const study::optimize::Result& r) {
  const analysis::GaitLimits& lim = a.config.limits;
  print_gait(f, "paper's reference", r.paper, lim);
  const double mu0 = r.paper.descriptors.specific_resistance;
  for (const auto* b : {&r.slsqp, &r.cobyla}) {
    const char* name = b == &r.slsqp ? "SLSQP" : "COBYLA";
    if (b->run < 0) {
      std::fprintf(f, "%s: no feasible optimum from %d starts\n", name, a.config.starts);
      continue;
    }
    const analysis::Optimum& o = r.runs[b->run].optimum;
    const std::string label = std::string(name) + " optimum (start " + std::to_string(r.runs[b->run].start) + ")";
    print_gait(f, label.c_str(), *o.best, lim);
    const double mu = o.best->descriptors.specific_resistance;
    const analysis::Verification& v = b->verification;
    std::fprintf(
        f,
        "  specific resistance %.2f %% below the paper's; %d-step walk: %s (T - Tset >= %.4f s, clearance >= %.5f m, "
        "peak |u_K| <= %.4f N m, multiplier ~ %.4f)\n",
        100.0 * (mu0 - mu) / mu0, v.steps, v.holds ? "limits hold" : "LIMITS VIOLATED", v.min_settling_margin,
        v.min_clearance, v.max_torque, v.multiplier_estimate);
  }
  for (const auto& p : r.pareto) {
    if (!p.optimum.best) {
      std::fprintf(f, "V >= %.3f m/s: no gait\n", p.min_speed);
      continue;
    }
    const analysis::GaitPoint& g = *p.optimum.best;
    std::fprintf(f, "V >= %.3f m/s: specific resistance = %.6f at V = %.5f, Tset %.4f%s\n", p.min_speed,
                 g.descriptors.specific_resistance, g.descriptors.speed, g.ref.Tset,
                 p.optimum.max_violation > 1e-6 ? " (infeasible)" : "");
  }
  std::fprintf(f, "%.1f s\n", r.seconds);
}

}  // namespace

void register_optimize(CLI::App& app) {
  auto a = std::make_shared<OptimizeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "optimize", "the knee reference of least specific resistance: eq. (4) or a Bezier flexion, NLopt");
  add_model_options(*cmd, a->config.model);
  cmd->add_option("--family", a->family,
                  "reference family: eq4 (Am, Tset, delta) or spline (Tset and the Bezier ordinates of the flexion)")
      ->check(CLI::IsMember({"eq4", "spline"}))
      ->capture_default_str();
  cmd->add_option("--objective", a->objective, "what is minimised: specific-resistance (mu: its old name)")
      ->check(CLI::IsMember({"specific-resistance", "mu"}))
      ->capture_default_str();
  cmd->add_option("--min-speed", a->min_speed, "least walking speed V [m/s]")->check(in(ValueDomain::positive()));
  cmd->add_option("--starts", a->config.starts, "starts (the first is --am --t-set --delta)")
      ->check(in(ValueDomain::count(1, 64)))
      ->capture_default_str();
  cmd->add_option("--shape-size", a->config.shape_size, "spline: free Bezier ordinates")
      ->check(in(ValueDomain::count(1, kMaxShape)))
      ->capture_default_str();
  add_seed(*cmd, a->config.seed);
  cmd->add_option("--fix", a->fix,
                  "hold these parameters (Am, Tset, delta) at their --am/--t-set/--delta values: a comma list "
                  "(--fix Tset,delta) or the flag repeated")
      ->delimiter(',')
      ->check(CLI::IsMember({"Am", "Tset", "delta"}));
  cmd->add_option("--max-torque", a->config.limits.max_torque, "limit on peak |u_K| while the knee is driven [N m]")
      ->check(in(ValueDomain::positive()))
      ->capture_default_str();
  cmd->add_option("--max-multiplier", a->config.limits.max_multiplier, "limit on the largest |multiplier|")
      ->check(in(ValueDomain::between(0.0, 1.0)))
      ->capture_default_str();
  cmd->add_option("--min-clearance", a->config.limits.min_clearance, "least mid-swing clearance [m]")
      ->check(in(ValueDomain::positive()))
      ->capture_default_str();
  cmd->add_option("--settle-margin", a->config.limits.settle_margin, "T >= Tset + this [s]")
      ->check(in(ValueDomain::non_negative()))
      ->capture_default_str();
  cmd->add_option("--pareto", a->pareto,
                  "also the front: least specific resistance for each least speed, comma-separated [m/s]");
  add_jobs(*cmd, a->config.threads);
  add_json(*cmd, a->json);
  add_quiet(*cmd, a->quiet);
  add_out(*cmd, a->out, Output::Result);
  cmd->callback([a] { run(*a); });
}

}  // namespace kneewalk::cli
