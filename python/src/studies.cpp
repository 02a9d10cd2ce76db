// The studies of Section 6: parameter sweeps (Figs. 12-14), the basin of attraction (Fig. 15)
// and its largest ball, set up as `kneewalk sweep`, `kneewalk basin` and `kneewalk basin-ball`
// set them up. They run on threads with the GIL released; their results do not depend on the
// thread count.
#include <chrono>
#include <cmath>
#include <optional>
#include <nlohmann/json.hpp>

#include "analysis/parallel.hpp"
#include "study/basin_ball.hpp"
#include "study/sweep.hpp"
#include "bindings.hpp"
#include "model/fields.hpp"

namespace kneewalk::python {

namespace {

struct Sweep {
  py::dict table;
  py::object summary;
  py::array_t<double> grid;
  py::object meta;
  std::string headline;
};

// As the CLI's basin_setup (app/cli/basin_options.cpp): the model, its scuffing, the rules, the control.
analysis::BasinSetup basin_setup(const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r,
                                 const std::string& scuffing, double slope, int max_steps, double capture_tol,
                                 double cycle_tol, const std::optional<double>& dfc_gain,
                                 const std::string& dfc_state) {
  const sim::WalkerInputs in = walker_inputs(p, r, scuffing, slope);
  analysis::BasinSetup s;
  s.params = in.params;
  s.ref = in.ref;
  s.sim.scuffing = in.scuffing;
  s.basin.max_steps = static_cast<int>(checked_count("max_steps", max_steps, ValueDomain::count(1, 1e6)));
  s.basin.capture_tol = checked("capture_tol", capture_tol, {.lo = 0.0, .hi = 1.0, .lo_open = true});
  s.basin.cycle_tol = checked("cycle_tol", cycle_tol, ValueDomain::between(0.0, 1.0));
  s.control = dfc_arg(dfc_gain, dfc_state);
  return s;
}

// scuffing defaults to 'ends-step' as the CLI's --scuffing does everywhere, so that the same
// call gives the same numbers as `kneewalk basin`; Fig. 15 itself has scuffing='ignored'.
#define BASIN_ARGS                                                                                      \
  py::arg("params") = py::none(), py::arg("reference") = py::none(), py::arg("scuffing") = "ends-step", \
  py::arg("max_steps") = analysis::BasinOptions{}.max_steps,                                            \
  py::arg("capture_tol") = analysis::BasinOptions{}.capture_tol,                                        \
  py::arg("cycle_tol") = analysis::BasinOptions{}.cycle_tol, py::arg("threads") = 0, py::kw_only(),     \
  py::arg("slope") = 0.0, py::arg("dfc_gain") = py::none(), py::arg("dfc_state") = "th1"
constexpr const char* kBasinArgsDoc =
    "params, reference: the model, objects or dicts (default Table I and the Section 6.3 reference);\n"
    "scuffing: 'ends-step' (the CLI's default) or 'ignored' (the paper's choice for Fig. 15); max_steps,\n"
    "capture_tol, cycle_tol: the membership rules of analysis/basin.hpp (as the CLI's --max-steps\n"
    "--capture-tol --cycle-tol); threads: 0 for KNEEWALK_THREADS or all cores; slope [rad] as --slope;\n"
    "dfc_gain, dfc_state: the basin of the gait under delayed feedback control, as --dfc-gain\n"
    "--dfc-state (each point walked by the controlled map from (x0, x0)). The fixed point is found\n"
    "first by Newton from the printed one.";

}  // namespace

void bind_studies(py::module_& m) {
  py::class_<Sweep>(m, "SweepResult", "A parameter study: the dataset of `kneewalk sweep -o` and its summary.")
      .def_readonly("table", &Sweep::table,
                    "{column: array}, the CSV's columns (R, the parameter, branch, period, T, V, mu, ...,\n"
                    "outcome, fp_T, ..., mult_max_abs); one row per branch point of every value")
      .def_readonly(
          "summary", &Sweep::summary,
          "per radius: convergence range, least specific resistance, period doublings (the sidecar's summary)")
      .def_readonly("grid", &Sweep::grid, "the swept values")
      .def_readonly("meta", &Sweep::meta, "the sidecar `kneewalk sweep -o` writes beside the CSV (summary included)")
      .def(
          "__getitem__", [](const Sweep& s, const std::string& c) -> py::object { return s.table[py::str(c)]; },
          "A column of the table.")
      .def(
          "to_dict",
          [](const Sweep& s) {
            return py::dict(py::arg("table") = py::dict(s.table),
                            py::arg("meta") = py::module_::import("copy").attr("deepcopy")(s.meta));
          },
          "{'table': {column: array}, 'meta': sidecar}: the CSV and sidecar of `kneewalk sweep -o`.")
      .def("__repr__", [](const Sweep& s) { return "SweepResult(" + s.headline + ")"; });

  m.def(
      "sweep",
      [](const std::string& param, double start, double stop, double step, const std::vector<double>& radii,
         const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r, const std::string& scuffing,
         int max_steps, bool fixed_points, int threads, double slope, const std::optional<double>& dfc_gain,
         const std::string& dfc_state) {
        study::sweep::Config spec;
        const auto which = analysis::parse_sweep_param(param);
        if (!which) throw std::invalid_argument("unknown parameter '" + param + "' (expected Am, delta or a2)");
        spec.param = *which;
        const SweptGrid g = swept_grid(start, stop, step, radii);
        spec.from = g.from;
        spec.to = g.to;
        spec.step = g.step;
        spec.radii = radii;
        const sim::WalkerInputs in = walker_inputs(p, r, scuffing, slope);
        spec.base = in.params;
        spec.ref = in.ref;
        spec.continuation.scuffing = in.scuffing;
        spec.continuation.control = dfc_arg(dfc_gain, dfc_state);
        spec.continuation.max_steps =
            static_cast<int>(checked_count("max_steps", max_steps, ValueDomain::count(1, 1e6)));
        spec.continuation.fixed_points = fixed_points;
        spec.threads = static_cast<int>(threads_of(threads));
        study::sweep::Result res;
        {
          py::gil_scoped_release unlocked;
          res = study::sweep::run(spec, interrupt_progress());
        }
        std::vector<double> grid = res.grid;
        const io::Dataset table = study::sweep::to_dataset(res);
        std::string headline = param + " from " + format_number(start) + " to " + format_number(stop) + " by " +
                               format_number(step) + ", " + std::to_string(res.grid.size()) + " values x " +
                               std::to_string(radii.size()) + " radii, " + std::to_string(table.rows()) + " rows";
        for (const auto& rs : res.summary)
          if (rs.any) headline += "; R=" + format_number(rs.R) + " converges";
        const nlohmann::json sidecar = study::sweep::sidecar(res);
        return Sweep{dataset_to_dict(table), json_to_python(sidecar.at("summary")), to_numpy(std::move(grid)),
                     json_to_python(sidecar), headline};
      },
      py::arg("param"), py::arg("start"), py::arg("stop"), py::arg("step") = study::sweep::Config{}.step,
      py::arg("radii") = study::sweep::Config{}.radii, py::arg("params") = py::none(),
      py::arg("reference") = py::none(), py::arg("scuffing") = "ends-step",
      py::arg("max_steps") = analysis::ContinuationOptions{}.max_steps, py::arg("fixed_points") = true,
      py::arg("threads") = 0, py::kw_only(), py::arg("slope") = 0.0, py::arg("dfc_gain") = py::none(),
      py::arg("dfc_state") = "th1",
      "Parameter study along param ('Am', 'delta' or 'a2', the Section 6.1 family) from start to stop\n"
      "by step, for each foot radius in radii, as `kneewalk sweep`: continuation from the base model's\n"
      "value outward, and the period-1 fixed point with its multipliers at every value.\n\n"
      "params, reference: the base model (R and the swept parameter replaced); scuffing: 'ends-step' or\n"
      "'ignored' (Figs. 13-14); max_steps: steps walked per value before giving up on settling; fixed_points:\n"
      "False skips Newton; threads: 0 for KNEEWALK_THREADS or all cores; slope [rad] as --slope; dfc_gain,\n"
      "dfc_state: the walk under delayed feedback control, as --dfc-gain --dfc-state.\n\n"
      "Returns SweepResult (table, summary, grid). Fig. 13 is sweep('Am', 1.0, 1.5, scuffing='ignored').");

  m.def(
      "basin",
      [](const std::string& slice, int res, const std::optional<BipedParams>& p,
         const std::optional<ReferenceParams>& r, const std::string& scuffing, int max_steps, double capture_tol,
         double cycle_tol, int threads, double slope, const std::optional<double>& dfc_gain,
         const std::string& dfc_state) {
        if (slice != "a" && slice != "b" && slice != "c" && slice != "volume")
          throw std::invalid_argument("slice = '" + slice + "': expected 'a', 'b', 'c' or 'volume'");
        study::basin::Config c;
        c.setup = basin_setup(p, r, scuffing, slope, max_steps, capture_tol, cycle_tol, dfc_gain, dfc_state);
        c.volume = slice == "volume";
        if (!c.volume) c.slices = slice;
        c.res = res;
        c.threads = static_cast<int>(threads_of(threads));
        std::optional<study::basin::Result> run;
        {
          py::gil_scoped_release unlocked;
          run = study::basin::run(c, interrupt_progress());
        }
        py::dict out = dataset_to_dict(study::basin::to_dataset(*run));
        out["fixed_point"] = run->model.gait.fp.x;
        return out;
      },
      py::arg("slice") = "a", py::arg("res") = study::basin::kDefaultSliceRes, BASIN_ARGS,
      (std::string("The basin of attraction on one of the paper's slices of Fig. 15 ('a': dtheta1 x dtheta2,\n"
                   "'b': |theta1| x dtheta1, 'c': |theta1| x dtheta2) or the 3-D 'volume', res points per axis,\n"
                   "as `kneewalk basin SLICE --res N` (or --volume).\n\n") +
       kBasinArgsDoc +
       "\n\nReturns {column: array} with the dataset's columns grid, i, ix, iy, iz, theta1, dtheta1,\n"
       "dtheta2, class (labels, see BasinClass), steps, period, and 'fixed_point'.")
          .c_str());

  m.def(
      "basin_points",
      [](const py::array_t<double>& points, const std::optional<BipedParams>& p,
         const std::optional<ReferenceParams>& r, const std::string& scuffing, int max_steps, double capture_tol,
         double cycle_tol, int threads, double slope, const std::optional<double>& dfc_gain,
         const std::string& dfc_state) {
        if (points.ndim() != 2 || points.shape(1) != 3)
          throw std::invalid_argument("points: expected an (n, 3) array of (theta1, dtheta1, dtheta2)");
        const analysis::BasinSetup s =
            basin_setup(p, r, scuffing, slope, max_steps, capture_tol, cycle_tol, dfc_gain, dfc_state);
        const unsigned n = threads_of(threads);
        const auto x = points.unchecked<2>();  // reads the caller's buffer in place, any strides
        const std::size_t count = static_cast<std::size_t>(points.shape(0));
        // The basin's own limit on points, as for a grid (`kneewalk basin --res`).
        if (static_cast<double>(count) > kMaxBasinPoints)
          throw std::invalid_argument("points: " + format_number(static_cast<double>(count)) +
                                      " rows, over the limit of " + format_number(kMaxBasinPoints) + " points");
        std::vector<std::int8_t> cls(count);
        std::vector<std::int32_t> steps(count), period(count);
        {
          py::gil_scoped_release unlocked;
          const analysis::BasinModel model = analysis::make_basin_model(s);
          analysis::parallel_for(count, n, [&](std::size_t i) {
            const analysis::BasinPoint b = model.classifier.classify(Vec3(x(i, 0), x(i, 1), x(i, 2)));
            cls[i] = static_cast<std::int8_t>(b.cls);
            steps[i] = b.steps;
            period[i] = b.period;
          });
        }
        py::dict out;
        out["class"] = to_numpy(std::move(cls));
        out["steps"] = to_numpy(std::move(steps));
        out["period"] = to_numpy(std::move(period));
        return out;
      },
      py::arg("points"), BASIN_ARGS,
      (std::string("Classifies arbitrary post-impact states: points is an (n, 3) array of (theta1, dtheta1,\n"
                   "dtheta2); a float64 array is read in place (any strides), other dtypes are converted.\n\n") +
       kBasinArgsDoc +
       "\n\nReturns {'class': int8 (BasinClass values), 'steps': int32, 'period': int32}, each of length n.")
          .c_str());

  m.def(
      "basin_ball",
      [](const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r, const std::string& scuffing,
         double slope, int directions, double march, double max_radius, double tolerance, double capture_tol,
         const std::optional<std::string>& slices, int threads) {
        // As `kneewalk basin-ball`: the basin's default rules but --capture-tol, no control.
        const analysis::BasinSetup s =
            basin_setup(p, r, scuffing, slope, analysis::BasinOptions{}.max_steps, capture_tol,
                        analysis::BasinOptions{}.cycle_tol, std::nullopt, "th1");
        study::basin_ball::Config c{s, {}, std::nullopt, static_cast<int>(threads_of(threads))};
        c.ball.directions = static_cast<int>(checked_count("directions", directions, ValueDomain::count(1, 1e6)));
        c.ball.march = checked("march", march, {.lo = 0.0, .hi = 1.0, .lo_open = true});
        c.ball.max_radius = checked("max_radius", max_radius, {.lo = 0.0, .hi = 10.0, .lo_open = true});
        c.ball.tolerance = checked("tolerance", tolerance, {.lo = 0.0, .hi = 1.0, .lo_open = true});
        nlohmann::json j;
        {
          py::gil_scoped_release unlocked;
          if (slices) c.slices = io::read_csv(*slices);
          j = study::basin_ball::summary(study::basin_ball::run(c, interrupt_progress()));
        }
        return StudyResult{"basin-ball",
                           "radius " + format_number(100.0 * j["radius"].get<double>()) + " % (paper 5.38 %), " +
                               std::to_string(c.ball.directions) + " directions, nearest exit " +
                               j["exit_class"].get<std::string>(),
                           json_to_python(j)};
      },
      py::arg("params") = py::none(), py::arg("reference") = py::none(), py::arg("scuffing") = "ends-step",
      py::kw_only(), py::arg("slope") = 0.0, py::arg("directions") = analysis::BallOptions{}.directions,
      py::arg("march") = analysis::BallOptions{}.march, py::arg("max_radius") = analysis::BallOptions{}.max_radius,
      py::arg("tolerance") = analysis::BallOptions{}.tolerance,
      py::arg("capture_tol") = analysis::BasinOptions{}.capture_tol, py::arg("slices") = py::none(),
      py::arg("threads") = 0,
      "The largest ball (relative metric) around the fixed point inside the basin, as `kneewalk\n"
      "basin-ball`: `directions` rays on a Fibonacci sphere, each marched out by `march` to `max_radius`\n"
      "and bisected to `tolerance`. The paper's 5.38 % has scuffing='ignored' (Section 6.3).\n\n"
      "params, reference: objects or dicts; slope [rad]; capture_tol as --capture-tol; slices: the path\n"
      "of a basin dataset (CSV) whose slices verify the radius, as --slices; threads as -j.\n\n"
      "Returns StudyResult; to_dict() is the `basin-ball --json` object (radius, paper, directions,\n"
      "worst_direction, worst_point, exit_class, slice_radii, seconds).");
}

}  // namespace kneewalk::python
