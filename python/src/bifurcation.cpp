// The studies beyond the paper that only the figure pipeline runs (no CLI command): the orbit
// diagram with the Newton cascade (study/bifurcation.hpp) and delayed feedback control
// (study/dfc.hpp), set up as their figure stages set them up (src/compute/orbit_data.cpp,
// dfc_region_data.cpp, dfc_compare_data.cpp, dfc_basin_data.cpp), so `kneewalk figure-data`
// writes the same numbers.
#include <cmath>
#include <complex>
#include <optional>
#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "model/fields.hpp"
#include "study/bifurcation.hpp"
#include "study/dfc.hpp"

namespace kneewalk::python {

namespace {

// A control with a gain of any value (0 included: the uncontrolled walker), as the specs' [dfc].
analysis::dfc::Control control_of(double gain, const std::string& state, double max_change) {
  analysis::dfc::Control c;
  c.gain = checked("dfc_gain", gain, ValueDomain{});
  const auto s = analysis::dfc::parse_feedback(state);
  if (!s) throw std::invalid_argument("dfc_state = '" + state + "': expected 'th1', 'dth1' or 'dth2'");
  c.state = *s;
  c.max_change = checked("max_change", max_change, ValueDomain::positive());
  return c;
}

constexpr const char* kFigureModelDoc =
    "params, reference: objects or dicts (the spec's [model] and [reference]; default Table I and the\n"
    "Section 5.2 reference); scuffing: 'ignored' (the stages' choice, as Figs. 13-14) or 'ends-step';\n"
    "slope [rad].";

}  // namespace

void bind_bifurcation(py::module_& m) {
  m.def(
      "orbit",
      [](const std::string& param, double start, double stop, double step, const std::vector<double>& radii,
         const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r, const std::string& scuffing,
         double slope, int transient, int record, int max_period, bool cascade, int threads) {
        namespace bf = study::bifurcation;
        bf::Config c;
        const auto which = analysis::parse_sweep_param(param);
        if (!which || *which == analysis::SweepParam::A2)
          throw std::invalid_argument("param = '" + param + "': expected 'Am' or 'delta'");
        c.param = *which;
        const SweptGrid g = swept_grid(start, stop, step, radii);
        c.from = g.from;
        c.to = g.to;
        c.step = g.step;
        c.radii = radii;
        const sim::WalkerInputs in = walker_inputs(p, r, scuffing, slope);
        c.base = in.params;
        c.ref = in.ref;
        c.scuffing = in.scuffing;
        c.orbit.transient = static_cast<int>(checked_count("transient", transient, ValueDomain::count(0, 1e6)));
        c.orbit.record = static_cast<int>(checked_count("record", record, ValueDomain::count(1, 1e6)));
        c.branches.max_period = static_cast<int>(checked_count("max_period", max_period, ValueDomain::count(1, 1024)));
        c.cascade = cascade;
        c.threads = static_cast<int>(threads_of(threads));
        std::optional<bf::Result> res;
        nlohmann::json meta;
        io::Dataset orbit, branches;
        {
          py::gil_scoped_release unlocked;
          res = bf::run(c, interrupt_progress());
          meta = bf::sidecar(*res);
          orbit = bf::to_orbit_dataset(*res);
          branches = bf::to_branch_dataset(*res);
        }
        std::string headline = param + " from " + format_number(start) + " to " + format_number(stop) + " by " +
                               format_number(step) + ", " + std::to_string(radii.size()) + " radii";
        for (const auto& rr : res->radii)
          headline += "; R=" + format_number(rr.R) + ": " + std::to_string(rr.cascade.flips.size()) + " flips";
        StudyResult out{"orbit", headline, py::none(), json_to_python(meta)};
        out.tables["orbit"] = dataset_to_dict(orbit);
        out.tables["branches"] = dataset_to_dict(branches);
        return out;
      },
      py::arg("param") = "Am", py::arg("start") = study::bifurcation::Config{}.from,
      py::arg("stop") = study::bifurcation::Config{}.to, py::arg("step") = study::bifurcation::Config{}.step,
      py::arg("radii") = study::bifurcation::Config{}.radii, py::arg("params") = py::none(),
      py::arg("reference") = py::none(), py::arg("scuffing") = "ignored", py::kw_only(), py::arg("slope") = 0.0,
      py::arg("transient") = analysis::bif::OrbitOptions{}.transient,
      py::arg("record") = analysis::bif::OrbitOptions{}.record,
      py::arg("max_period") = analysis::bif::BranchOptions{}.max_period, py::arg("cascade") = true,
      py::arg("threads") = 0,
      (std::string("The orbit diagram along param ('Am' or 'delta') from start to stop by step for each foot\n"
                   "radius, with the Newton cascade of period 1, 2, 4, ... branches and their flips, as the\n"
                   "figure stages orbit_am and orbit_delta (`kneewalk figure-data orbit_am`; their [bifurcation]\n"
                   "keys transient, record, max_period). cascade=False skips the Newton branches.\n\n") +
       kFigureModelDoc +
       "\n\nReturns StudyResult: tables['orbit'] (R, <param>, n, th1, dth1, dth2, outcome, lyapunov) and\n"
       "tables['branches'] (R, <param>, period, point, th1, dth1, dth2, stable, mult_neg_real, rho), the\n"
       "stage's <id>.csv and <id>_branches.csv; meta their sidecar (flips, ratios, range ends).")
          .c_str());

  m.def(
      "dfc_region",
      [](const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r, const std::string& scuffing,
         double slope, double dfc_gain, const std::string& dfc_state, double max_change, double am_from, double am_to,
         double am_step, double k_from, double k_to, int k_samples) {
        study::dfc::RegionConfig c;
        const sim::WalkerInputs in = walker_inputs(p, r, scuffing, slope);
        c.base = in.params;
        c.ref = in.ref;
        c.scuffing = in.scuffing;
        c.control = control_of(dfc_gain, dfc_state, max_change);
        c.am_from = checked("am_from", am_from, {});
        c.am_to = checked("am_to", am_to, {});
        c.am_step = checked("am_step", am_step, ValueDomain::positive());
        if (!(c.am_to >= c.am_from))
          throw std::invalid_argument("am_to = " + format_number(am_to) +
                                      " is below am_from = " + format_number(am_from));
        c.k_from = checked("k_from", k_from, {});
        c.k_to = checked("k_to", k_to, {});
        c.k_samples = static_cast<int>(checked_count("k_samples", k_samples, ValueDomain::count(1, 1e6)));
        std::optional<study::dfc::Region> res;
        nlohmann::json meta;
        io::Dataset table;
        {
          py::gil_scoped_release unlocked;
          res = study::dfc::run(c);
          meta = study::dfc::sidecar(*res);
          table = study::dfc::to_dataset(*res);
        }
        StudyResult out{"dfc_region",
                        std::to_string(res->am_grid.size()) + " values of Am x " + std::to_string(res->k_grid.size()) +
                            " gains K in [" + format_number(c.k_from) + ", " + format_number(c.k_to) + "], state " +
                            dfc_state,
                        py::none(), json_to_python(meta)};
        out.tables["dfc_region"] = dataset_to_dict(table);
        return out;
      },
      py::arg("params") = py::none(), py::arg("reference") = py::none(), py::arg("scuffing") = "ignored", py::kw_only(),
      py::arg("slope") = 0.0, py::arg("dfc_gain") = 2.0, py::arg("dfc_state") = "th1",
      py::arg("max_change") = analysis::dfc::Control{}.max_change,
      py::arg("am_from") = study::dfc::RegionConfig{}.am_from, py::arg("am_to") = study::dfc::RegionConfig{}.am_to,
      py::arg("am_step") = study::dfc::RegionConfig{}.am_step, py::arg("k_from") = study::dfc::RegionConfig{}.k_from,
      py::arg("k_to") = study::dfc::RegionConfig{}.k_to, py::arg("k_samples") = study::dfc::RegionConfig{}.k_samples,
      (std::string("The (Am, K) stability region of the period-1 gait under delayed feedback control\n"
                   "A_m,k = A_m + K (x_k - x_k-1) of dfc_state, as the figure stage dfc_region (`kneewalk\n"
                   "figure-data dfc_region`; its [dfc] keys gain, state, max_change, Am_from, Am_to, Am_step,\n"
                   "K_from, K_to, K_samples): the spectral radius at every (Am, K), the stabilising gain\n"
                   "intervals per state, and the radius at dfc_gain followed alone.\n\n") +
       kFigureModelDoc +
       "\n\nReturns StudyResult: tables['dfc_region'] (Am, K, rho; NaN where no fixed point), meta its sidecar.")
          .c_str());

  m.def(
      "dfc_compare",
      [](const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r, const std::string& scuffing,
         double slope, double dfc_gain, const std::string& dfc_state, double max_change, int steps, double kick) {
        study::dfc::CompareConfig c;
        const sim::WalkerInputs in = walker_inputs(p, r, scuffing, slope);
        c.base = in.params;
        c.ref = in.ref;
        c.scuffing = in.scuffing;
        c.control = control_of(dfc_gain, dfc_state, max_change);
        c.steps = static_cast<int>(checked_count("steps", steps, ValueDomain::count(1, 1e6)));
        c.kick = checked("kick", kick, {});
        std::optional<study::dfc::Compare> res;
        nlohmann::json meta;
        io::Dataset table;
        {
          py::gil_scoped_release unlocked;
          res = study::dfc::run(c);
          meta = study::dfc::sidecar(*res);
          table = study::dfc::to_dataset(*res);
        }
        const double rho = res->controlled_multipliers.empty() ? NAN : std::abs(res->controlled_multipliers[0]);
        StudyResult out{"dfc_compare",
                        "Am=" + format_number(c.ref.Am) + ", K=" + format_number(dfc_gain) + " on " + dfc_state + ", " +
                            std::to_string(c.steps) + " steps: controlled spectral radius " + format_number(rho),
                        py::none(), json_to_python(meta)};
        out.tables["dfc_compare"] = dataset_to_dict(table);
        return out;
      },
      py::arg("params") = py::none(), py::arg("reference") = py::none(), py::arg("scuffing") = "ignored", py::kw_only(),
      py::arg("slope") = 0.0, py::arg("dfc_gain") = 2.0, py::arg("dfc_state") = "th1",
      py::arg("max_change") = analysis::dfc::Control{}.max_change, py::arg("steps") = study::dfc::CompareConfig{}.steps,
      py::arg("kick") = study::dfc::CompareConfig{}.kick,
      (std::string("The walker under delayed feedback control against the uncontrolled one, both from the\n"
                   "period-1 fixed point displaced by `kick` in every component, as the figure stage\n"
                   "dfc_compare (`kneewalk figure-data dfc_compare`; its [dfc] keys gain, state, max_change,\n"
                   "steps, kick). Give a reference beyond the flip (the stage's Am = 1.35).\n\n") +
       kFigureModelDoc +
       "\n\nReturns StudyResult: tables['dfc_compare'] (k, dth1_uncontrolled, dth1_controlled, Am_controlled,\n"
       "error_uncontrolled, error_controlled), meta its sidecar (multipliers, the period-2 orbit).")
          .c_str());

  m.def(
      "dfc_basin",
      [](const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r, const std::string& scuffing,
         double slope, double dfc_gain, const std::string& dfc_state, double max_change, double am_beyond, int res,
         int max_steps, double capture_tol, double cycle_tol, int max_period, int threads) {
        study::dfc::BasinConfig c;
        const sim::WalkerInputs in = walker_inputs(p, r, scuffing, slope);
        c.setup.params = in.params;
        c.setup.ref = in.ref;
        c.setup.sim.scuffing = in.scuffing;
        c.setup.basin.max_steps = static_cast<int>(checked_count("max_steps", max_steps, ValueDomain::count(1, 1e6)));
        c.setup.basin.capture_tol = checked("capture_tol", capture_tol, {.lo = 0.0, .hi = 1.0, .lo_open = true});
        c.setup.basin.cycle_tol = checked("cycle_tol", cycle_tol, ValueDomain::between(0.0, 1.0));
        c.setup.basin.max_period =
            static_cast<int>(checked_count("max_period", max_period, ValueDomain::count(1, 1024)));
        c.control = control_of(dfc_gain, dfc_state, max_change);
        c.am_beyond = checked("am_beyond", am_beyond, {});
        c.res = static_cast<int>(checked_count("res", res, ValueDomain::count(2, kMaxBasinRes)));
        c.threads = static_cast<int>(threads_of(threads));
        nlohmann::json meta;
        io::Dataset table;
        {
          py::gil_scoped_release unlocked;
          const study::dfc::Basin b = study::dfc::run(c);
          meta = study::dfc::sidecar(b);
          table = study::dfc::to_dataset(b);
        }
        const nlohmann::json& sum = meta["summary"];
        std::string headline = std::to_string(c.res) + "x" + std::to_string(c.res) + " slice (b), basin share";
        for (const char* panel : {"uncontrolled", "controlled", "beyond"})
          headline +=
              std::string(" ") + panel + " " + format_number(100.0 * sum[panel]["basin_share"].get<double>()) + " %";
        StudyResult out{"dfc_basin", headline, py::none(), json_to_python(meta)};
        out.tables["dfc_basin"] = dataset_to_dict(table);
        return out;
      },
      py::arg("params") = py::none(), py::arg("reference") = py::none(), py::arg("scuffing") = "ignored", py::kw_only(),
      py::arg("slope") = 0.0, py::arg("dfc_gain") = 2.0, py::arg("dfc_state") = "th1",
      py::arg("max_change") = analysis::dfc::Control{}.max_change,
      py::arg("am_beyond") = study::dfc::BasinConfig{}.am_beyond, py::arg("res") = study::basin::kDefaultSliceRes,
      py::arg("max_steps") = analysis::BasinOptions{}.max_steps,
      py::arg("capture_tol") = analysis::BasinOptions{}.capture_tol,
      py::arg("cycle_tol") = analysis::BasinOptions{}.cycle_tol,
      py::arg("max_period") = analysis::BasinOptions{}.max_period, py::arg("threads") = 0,
      (std::string("The basin of the controlled gait on Fig. 15's slice (b) in three panels, as the figure\n"
                   "stage dfc_basin (`kneewalk figure-data dfc_basin`; its [basin] keys res, max_steps,\n"
                   "capture_tol, cycle_tol, max_period and [dfc] gain, state, max_change, Am_beyond): the\n"
                   "uncontrolled basin at the reference's Am, the controlled one at the same Am, and the\n"
                   "controlled one at am_beyond, each cell walked by the controlled map from (x0, x0).\n\n") +
       kFigureModelDoc +
       "\n\nReturns StudyResult: tables['dfc_basin'] (the basin columns, `grid` naming the panel), meta the\n"
       "sidecar (per-panel summary, the comparison with the uncontrolled basin).")
          .c_str());
}

}  // namespace kneewalk::python
