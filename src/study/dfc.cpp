#include "study/dfc.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include <stdexcept>
#include <nlohmann/json.hpp>

#include "model/fields.hpp"
#include "study/basin.hpp"
#include "study/params_json.hpp"

namespace kneewalk::study::dfc {

using namespace analysis;
using analysis::dfc::Control;
using analysis::dfc::Feedback;

namespace {

sim::SimOptions sim_options(sim::Scuffing s) {
  sim::SimOptions so;
  so.scuffing = s;
  so.measure_work = true;
  return so;
}

nlohmann::json intervals_json(const std::vector<Interval>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& i : v) out.push_back({i.lo, i.hi});
  return out;
}

double mean_abs_distance(const Vec3& a, const Vec3& b) { return (a - b).cwiseAbs().maxCoeff(); }

nlohmann::json moduli(const std::vector<std::complex<double>>& mu) {
  nlohmann::json out = nlohmann::json::array();
  for (auto m : mu) out.push_back(std::abs(m));
  return out;
}

nlohmann::json pairs(const std::vector<std::complex<double>>& mu) {  // [re, im]
  nlohmann::json out = nlohmann::json::array();
  for (auto m : mu) out.push_back({m.real(), m.imag()});
  return out;
}

}  // namespace

Region run(const RegionConfig& c, const Progress& progress) {
  Region r;
  r.config = c;
  r.am_grid = sweep_grid(c.am_from, c.am_to, c.am_step);
  for (int i = 0; i < c.k_samples; ++i)
    r.k_grid.push_back(c.k_from + (c.k_to - c.k_from) * i / std::max(1, c.k_samples - 1));
  r.values.resize(r.am_grid.size());
  const ProgressFn advance = progress.phase("dfc region", r.am_grid.size());
  // The fixed point continued from the nominal A_m outward, as the parameter studies do.
  std::size_t s = 0;
  for (std::size_t i = 1; i < r.am_grid.size(); ++i)
    if (std::abs(r.am_grid[i] - c.ref.Am) < std::abs(r.am_grid[s] - c.ref.Am)) s = i;
  for (const int dir : {+1, -1}) {
    Vec3 guess = paper_fixed_point();
    bool first = true;
    for (long i = dir > 0 ? static_cast<long>(s) : static_cast<long>(s) - 1;
         i >= 0 && i < static_cast<long>(r.am_grid.size()); i += dir) {
      RegionValue& v = r.values[i];
      v.Am = r.am_grid[i];
      ReferenceParams ref = c.ref;
      ref.Am = v.Am;
      const sim::Walker w(c.base, ref, sim_options(c.scuffing));
      const GaitFixedPoint g = first ? locate_gait(w, guess, 300) : find_gait(w, guess);
      first = false;
      const auto lin = g.fp.converged ? analysis::dfc::linearise(w, g.fp.x) : std::nullopt;
      if (!lin) {
        v.failure = g.fp.converged ? "linearisation failed" : std::string(sim::to_string(g.failure));
        if (g.failure == sim::Outcome::Walked) v.failure = "fold (Newton failed)";
        if (advance) advance();
        continue;
      }
      v.fp = true;
      guess = g.fp.x;
      v.rho_uncontrolled = g.fp.spectral_radius();
      for (double K : r.k_grid)
        v.rho.push_back(analysis::dfc::controlled_radius(*lin, {.gain = K, .state = c.control.state}));
      for (const Feedback f : {Feedback::Th1, Feedback::Dth1, Feedback::Dth2})
        v.by_state.push_back(analysis::dfc::stabilising_gains(*lin, f, c.k_from, c.k_to, c.k_samples));
      Control at = c.control;
      v.rho_at_gain = analysis::dfc::controlled_radius(*lin, at);
      if (advance) advance();
    }
  }
  return r;
}

io::Dataset to_dataset(const Region& r) {
  io::Dataset d({"Am", "K", "rho", "rho_uncontrolled"});
  for (const RegionValue& v : r.values)
    for (std::size_t k = 0; k < r.k_grid.size(); ++k)
      d.add_row({io::number(v.Am), io::number(r.k_grid[k]), v.fp ? io::number(v.rho[k]) : "nan",
                 v.fp ? io::number(v.rho_uncontrolled) : "nan"});
  return d;
}

nlohmann::json sidecar(const Region& r) {
  const RegionConfig& c = r.config;
  // The runs of the grid around the nominal A_m where the gait is stable: without control, with
  // the followed gain, and with some gain of the scanned range (of the region's state).
  std::size_t s = 0;
  for (std::size_t i = 1; i < r.am_grid.size(); ++i)
    if (std::abs(r.am_grid[i] - c.ref.Am) < std::abs(r.am_grid[s] - c.ref.Am)) s = i;
  // With the spectral radius along the run, its upper end is also interpolated linearly to where
  // the radius crosses 1 (null when the next value has no fixed point or the grid ends).
  auto run = [&](auto stable, auto radius) -> nlohmann::json {
    if (!stable(r.values[s])) return nullptr;
    std::size_t lo = s, hi = s;
    while (lo > 0 && stable(r.values[lo - 1])) --lo;
    while (hi + 1 < r.values.size() && stable(r.values[hi + 1])) ++hi;
    nlohmann::json crossing = nullptr;
    if (hi + 1 < r.values.size() && r.values[hi + 1].fp) {
      const double a = radius(r.values[hi]), b = radius(r.values[hi + 1]);
      crossing = r.am_grid[hi] + (r.am_grid[hi + 1] - r.am_grid[hi]) * (1.0 - a) / (b - a);
    }
    return {{"from", r.am_grid[lo]},
            {"to", r.am_grid[hi]},
            {"to_interpolated", crossing},
            {"lower_is_grid_end", lo == 0},
            {"upper_is_grid_end", hi + 1 == r.values.size()}};
  };
  auto rho0 = [](const RegionValue& v) { return v.rho_uncontrolled; };
  auto rho_k = [](const RegionValue& v) { return v.rho_at_gain; };
  const int state = static_cast<int>(c.control.state);
  nlohmann::json values = nlohmann::json::array();
  for (const RegionValue& v : r.values) {
    nlohmann::json j{{"Am", v.Am}, {"fixed_point", v.fp}};
    if (!v.fp) {
      j["failure"] = v.failure;
    } else {
      j["rho_uncontrolled"] = v.rho_uncontrolled;
      j["rho_at_gain"] = v.rho_at_gain;
      j["stabilising_gains"] = {{"th1", intervals_json(v.by_state[0])},
                                {"dth1", intervals_json(v.by_state[1])},
                                {"dth2", intervals_json(v.by_state[2])}};
    }
    values.push_back(j);
  }
  return {{"model", to_json(c.base)},
          {"reference", to_json(c.ref)},
          {"scuffing", sim::to_string(c.scuffing)},
          {"state", std::string(analysis::dfc::to_string(c.control.state))},
          {"gain", c.control.gain},
          {"K_range", {c.k_from, c.k_to}},
          {"K_samples", c.k_samples},
          {"Am_grid", {c.am_from, c.am_to, c.am_step}},
          {"stable_uncontrolled", run([](const RegionValue& v) { return v.fp && v.rho_uncontrolled < 1.0; }, rho0)},
          {"stable_at_gain", run([](const RegionValue& v) { return v.fp && v.rho_at_gain < 1.0; }, rho_k)},
          {"stabilisable", run([&](const RegionValue& v) { return v.fp && !v.by_state[state].empty(); }, rho_k)},
          {"values", values}};
}

Compare run(const CompareConfig& c) {
  Compare r;
  r.config = c;
  // The walks at Newton's tolerance, so that the controlled walk's limit is the fixed point to
  // ~1e-11 rather than to the integrator's default error.
  sim::SimOptions so = sim_options(c.scuffing);
  so.tol.abs = so.tol.rel = kNewtonTolerance;
  const sim::Walker w(c.base, c.ref, so);
  r.gait = locate_gait(w, paper_fixed_point(), 300);
  if (!r.gait.fp.converged)
    throw std::runtime_error("dfc comparison: no period-1 gait at A_m = " + format_number(c.ref.Am));
  const Vec3 start = r.gait.fp.x + Vec3::Constant(c.kick);
  r.uncontrolled = analysis::dfc::controlled_walk(w, Control{.gain = 0.0, .state = c.control.state}, start, c.steps);
  r.controlled = analysis::dfc::controlled_walk(w, c.control, start, c.steps);
  r.controlled_fp = analysis::dfc::find_controlled_gait(w, c.control, r.controlled.states.back());
  if (const auto lin = analysis::dfc::linearise(w, r.gait.fp.x))
    r.controlled_multipliers = analysis::dfc::controlled_multipliers(*lin, c.control);
  r.period2 = bif::find_orbit(w, r.uncontrolled.states.back(), 2);
  if (r.period2)
    for (const Vec3& x : r.period2->points) r.period2_steps.push_back(describe(c.base, w.step(sim::from_section(x))));
  return r;
}

io::Dataset to_dataset(const Compare& r) {
  io::Dataset d(
      {"k", "dth1_uncontrolled", "dth1_controlled", "Am_controlled", "error_uncontrolled", "error_controlled"});
  const Vec3 x = r.gait.fp.x;
  const std::size_t n = std::max(r.uncontrolled.states.size(), r.controlled.states.size());
  auto at = [&](const analysis::dfc::ControlledWalk& wk, std::size_t k, auto f) {
    return k < wk.states.size() ? io::number(f(wk.states[k])) : std::string("nan");
  };
  for (std::size_t k = 0; k < n; ++k)
    d.add_row({std::to_string(k), at(r.uncontrolled, k, [](const Vec3& s) { return s[1]; }),
               at(r.controlled, k, [](const Vec3& s) { return s[1]; }),
               k < r.controlled.amplitudes.size() ? io::number(r.controlled.amplitudes[k]) : "nan",
               at(r.uncontrolled, k, [&](const Vec3& s) { return mean_abs_distance(s, x); }),
               at(r.controlled, k, [&](const Vec3& s) { return mean_abs_distance(s, x); })});
  return d;
}

nlohmann::json sidecar(const Compare& r) {
  const CompareConfig& c = r.config;
  auto cplx = [](const std::vector<std::complex<double>>& m) {
    nlohmann::json out = nlohmann::json::array();
    for (auto z : m) out.push_back({z.real(), z.imag()});
    return out;
  };
  auto gait = [](const GaitDescriptors& d) {
    return nlohmann::json{{"T", d.step_period}, {"V", d.speed}, {"mu", d.specific_resistance}};
  };
  const Vec3 x = r.gait.fp.x;
  nlohmann::json j{{"model", to_json(c.base)},
                   {"reference", to_json(c.ref)},
                   {"scuffing", sim::to_string(c.scuffing)},
                   {"state", std::string(analysis::dfc::to_string(c.control.state))},
                   {"gain", c.control.gain},
                   {"max_change", c.control.max_change},
                   {"steps", c.steps},
                   {"kick", c.kick},
                   {"fixed_point", {x[0], x[1], x[2]}},
                   {"multipliers_uncontrolled", cplx(r.gait.fp.multipliers)},
                   {"rho_uncontrolled", r.gait.fp.spectral_radius()},
                   {"multipliers_controlled", cplx(r.controlled_multipliers)},
                   {"rho_controlled", r.controlled_multipliers.empty() ? NAN : std::abs(r.controlled_multipliers[0])},
                   {"period1", gait(describe(c.base, r.gait.step))}};
  const auto& ctl = r.controlled;
  j["controlled_walk"] = {
      {"outcome", sim::to_string(ctl.outcome)},
      {"steps", ctl.states.size() - 1},
      {"final_distance_to_fixed_point", mean_abs_distance(ctl.states.back(), x)},
      {"final_step_change",
       ctl.states.size() > 1 ? mean_abs_distance(ctl.states.back(), ctl.states[ctl.states.size() - 2]) : NAN}};
  const auto& fp = r.controlled_fp;
  j["controlled_newton"] = {
      {"converged", fp.converged},
      {"residual", fp.residual},
      {"distance_to_uncontrolled",
       fp.converged ? std::max(mean_abs_distance(fp.x.head<3>(), x), mean_abs_distance(fp.x.tail<3>(), x)) : NAN},
      {"multipliers", cplx(fp.multipliers)}};
  j["uncontrolled_walk"] = {{"outcome", sim::to_string(r.uncontrolled.outcome)},
                            {"steps", r.uncontrolled.states.size() - 1}};
  if (r.period2 && r.period2_steps.size() == 2) {
    const Vec3 a = r.period2->points[0], b = r.period2->points[1];
    const auto& s = r.period2_steps;
    const double T = s[0].step_period + s[1].step_period, L = s[0].step_length + s[1].step_length;
    const double W = s[0].knee_work + s[1].knee_work;
    const double V = L / T, mu = (W / T) / (c.base.total_mass() * c.base.g * V);
    j["period2"] = {{"points", {{a[0], a[1], a[2]}, {b[0], b[1], b[2]}}},
                    {"separation", mean_abs_distance(a, b)},
                    {"multipliers", cplx(r.period2->multipliers)},
                    {"stable", r.period2->stable()},
                    {"steps", {gait(s[0]), gait(s[1])}},
                    {"mean", {{"T", T / 2}, {"V", V}, {"mu", mu}}},
                    {"walk_distance_to_orbit", std::min(mean_abs_distance(r.uncontrolled.states.back(), a),
                                                        mean_abs_distance(r.uncontrolled.states.back(), b))}};
    j["gaits"] = {{{"gait", "period 1, controlled (= the unstable uncontrolled fixed point)"},
                   {"T", j["period1"]["T"]},
                   {"V", j["period1"]["V"]},
                   {"mu", j["period1"]["mu"]}},
                  {{"gait", "period 2, uncontrolled: mean of its two steps"}, {"T", T / 2}, {"V", V}, {"mu", mu}},
                  {{"gait", "period 2, uncontrolled: its first step"},
                   {"T", s[0].step_period},
                   {"V", s[0].speed},
                   {"mu", s[0].specific_resistance}},
                  {{"gait", "period 2, uncontrolled: its second step"},
                   {"T", s[1].step_period},
                   {"V", s[1].speed},
                   {"mu", s[1].specific_resistance}}};
  } else {
    j["period2"] = nullptr;
  }
  return j;
}

Basin run(const BasinConfig& c, const Progress& progress) {
  Basin b;
  b.config = c;
  struct Panel {
    const char* name;
    double Am;
    bool controlled;
  };
  const Panel panels[] = {
      {"uncontrolled", c.setup.ref.Am, false}, {"controlled", c.setup.ref.Am, true}, {"beyond", c.am_beyond, true}};
  const ProgressFn advance = progress.phase("dfc basin", std::size(panels));
  for (const Panel& p : panels) {
    study::basin::Config bc;
    bc.setup = c.setup;
    bc.setup.ref.Am = p.Am;
    if (p.controlled) bc.setup.control = c.control;
    bc.slices = std::string("b");  // a move: GCC 12 warns -Wrestrict (falsely) on assigning the literal
    bc.res = c.res;
    bc.threads = c.threads;
    b.panels.push_back(
        {.name = p.name, .Am = p.Am, .controlled = p.controlled, .config = bc, .run = study::basin::run(bc)});
    if (advance) advance();
  }
  return b;
}

io::Dataset to_dataset(const Basin& b) {
  io::Dataset all(study::basin::columns());
  for (const BasinPanel& p : b.panels) {
    // The panel's rows under its own grid name; the rows come in index order.
    const io::Dataset d = study::basin::to_dataset(p.run);
    for (std::size_t row = 0; row < d.rows(); ++row) {
      std::vector<std::string> cells(d.columns().size());
      for (std::size_t k = 0; k < cells.size(); ++k) cells[k] = d.cell(row, k);
      cells[0] = p.name;  // column "grid"
      all.add_row(std::move(cells));
    }
  }
  return all;
}

nlohmann::json sidecar(const Basin& b) {
  nlohmann::json grids = nlohmann::json::array(), summary = nlohmann::json::object(), rows = nlohmann::json::array();
  std::vector<std::vector<std::size_t>> members;  // each panel's member cells (grid index), ascending
  for (const BasinPanel& p : b.panels) {
    const study::basin::Result& r = p.run;
    const io::Dataset data = study::basin::to_dataset(r);
    analysis::BasinGrid g = r.grids.at(0);
    g.name = p.name;
    grids.push_back(g.to_json());
    const study::basin::Summary sum = study::basin::summarize(data);
    const double nearest = study::basin::slice_ball_radius(data, r.model.classifier.metric(), "b");
    const double cell = study::basin::cell_diagonal(g, r.model.classifier.metric());
    const Vec3& x = r.model.gait.fp.x;
    nlohmann::json s{{"Am", p.Am},
                     {"controlled", p.controlled},
                     {"points", sum.points},
                     {"basin_share", sum.share(analysis::BasinClass::Basin)},
                     {"mean_steps", sum.mean_steps},
                     {"nearest_non_member", nearest},
                     {"cell_diagonal", cell},
                     {"contains_fixed_point", nearest > cell},
                     {"fixed_point", {x[0], x[1], x[2]}},
                     {"uncontrolled_radius", std::abs(r.model.gait.fp.multipliers.at(0))}};
    if (p.controlled) {
      s["multipliers"] = pairs(r.model.controlled_multipliers);
      s["multiplier_moduli"] = moduli(r.model.controlled_multipliers);
      s["radius"] = std::abs(r.model.controlled_multipliers.at(0));
    } else {
      s["multipliers"] = pairs(r.model.gait.fp.multipliers);
      s["multiplier_moduli"] = moduli(r.model.gait.fp.multipliers);
      s["radius"] = std::abs(r.model.gait.fp.multipliers.at(0));
    }
    summary[p.name] = s;
    rows.push_back({{"panel", std::string(p.controlled ? "controlled" : "uncontrolled") +
                                  (p.name == "beyond" ? ", beyond the flip" : "")},
                    {"Am", p.Am},
                    {"basin_share", s["basin_share"]},
                    {"radius", s["radius"]},
                    {"mean_steps", s["mean_steps"]}});
    const auto classes = data.strings("class");
    const auto index = data.numbers("i");
    std::vector<std::size_t> in;
    for (std::size_t row = 0; row < data.rows(); ++row)
      if (classes[row] == analysis::to_string(analysis::BasinClass::Basin))
        in.push_back(static_cast<std::size_t>(index[row]));
    members.push_back(std::move(in));
  }
  // The comparison with Fig. 15(b) on the same grid (panels 0 and 1 share the fixed point).
  const auto& plain = members[0];
  const auto& ctl = members[1];
  std::size_t kept = 0;
  for (std::size_t i : plain) kept += std::binary_search(ctl.begin(), ctl.end(), i);
  const BasinPanel& uncontrolled = b.panels.at(0);
  nlohmann::json j = study::basin::sidecar(uncontrolled.run);
  j["grids"] = grids;
  j["dfc"] = analysis::dfc::to_json(b.config.control);
  j["summary"] = summary;
  j["rows"] = rows;
  j["comparison"] = {{"size_ratio", summary["controlled"]["basin_share"].get<double>() /
                                        summary["uncontrolled"]["basin_share"].get<double>()},
                     {"kept_share", plain.empty() ? 0.0 : double(kept) / plain.size()}};
  return j;
}

}  // namespace kneewalk::study::dfc
