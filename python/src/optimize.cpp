// The gait optimisation (study/optimize.hpp), set up as `kneewalk optimize` sets it up
// (app/cli/optimize_cmd.cpp): family, fixed parameters, limits, seeded starts, Pareto speeds.
#include <optional>
#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "model/fields.hpp"
#include "model/kneed_biped.hpp"
#include "study/optimize.hpp"

namespace kneewalk::python {

void bind_optimize(py::module_& m) {
  m.def(
      "optimize",
      [](const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r, const std::string& scuffing,
         double slope, const std::string& family, const std::string& objective, const std::optional<double>& min_speed,
         int starts, int shape_size, unsigned long seed, const std::vector<std::string>& fix, double max_torque,
         double max_multiplier, double min_clearance, double settle_margin, const std::vector<double>& pareto,
         int threads) {
        study::optimize::Config c;
        c.model = walker_inputs(p, r, scuffing, slope);
        if (family != "eq4" && family != "spline")
          throw std::invalid_argument("family = '" + family + "': expected 'eq4' or 'spline'");
        if (objective != "specific-resistance" && objective != "mu")
          throw std::invalid_argument("objective = '" + objective + "': expected 'specific-resistance'");
        if (family == "spline") c.family = analysis::Family::Bezier;
        if (!fix.empty() && c.family != analysis::Family::Eq4)
          throw std::invalid_argument("fix holds eq. (4) parameters; it needs family='eq4'");
        for (const std::string& name : fix) {
          if (name != "Am" && name != "Tset" && name != "delta")
            throw std::invalid_argument("fix: '" + name + "' is not one of Am, Tset, delta");
          c.free[name == "Am" ? 0 : name == "Tset" ? 1 : 2] = false;
        }
        if (min_speed) c.limits.min_speed = checked("min_speed", *min_speed, ValueDomain::positive());
        c.starts = static_cast<int>(checked_count("starts", starts, ValueDomain::count(1, 64)));
        c.shape_size = static_cast<int>(checked_count("shape_size", shape_size, ValueDomain::count(1, kMaxShape)));
        c.seed = seed;
        c.limits.max_torque = checked("max_torque", max_torque, ValueDomain::positive());
        c.limits.max_multiplier = checked("max_multiplier", max_multiplier, ValueDomain::between(0.0, 1.0));
        c.limits.min_clearance = checked("min_clearance", min_clearance, ValueDomain::positive());
        c.limits.settle_margin = checked("settle_margin", settle_margin, ValueDomain::non_negative());
        for (double v : pareto) checked("pareto", v, ValueDomain::positive());
        c.pareto_speeds = pareto;
        c.threads = static_cast<int>(threads_of(threads));
        std::optional<study::optimize::Result> res;
        {
          py::gil_scoped_release unlocked;
          res = study::optimize::run(c, interrupt_progress());
        }
        // The least-mu feasible optimum: SLSQP's, else COBYLA's (as the figure stages take it).
        const study::optimize::Best& b = res->slsqp.run >= 0 ? res->slsqp : res->cobyla;
        const analysis::GaitPoint* best =
            b.run >= 0 ? &*res->runs[static_cast<std::size_t>(b.run)].optimum.best : nullptr;
        const double mu0 = res->paper.descriptors.specific_resistance;
        std::string headline = family + ", " + std::to_string(c.starts) + " starts: ";
        headline += best ? "specific resistance " + format_number(best->descriptors.specific_resistance) +
                               " (paper's " + format_number(mu0) + ") by " + (&b == &res->slsqp ? "SLSQP" : "COBYLA")
                         : "no feasible optimum (paper's specific resistance " + format_number(mu0) + ")";
        StudyResult out{"optimize", headline, json_to_python(study::optimize::sidecar(*res))};
        out.extras["reference"] = best ? py::cast(best->ref) : py::none();
        out.extras["specific_resistance"] = best ? py::cast(best->descriptors.specific_resistance) : py::none();
        return out;
      },
      py::arg("params") = py::none(), py::arg("reference") = py::none(), py::arg("scuffing") = "ends-step",
      py::kw_only(), py::arg("slope") = 0.0, py::arg("family") = "eq4", py::arg("objective") = "specific-resistance",
      py::arg("min_speed") = py::none(), py::arg("starts") = study::optimize::Config{}.starts,
      py::arg("shape_size") = study::optimize::Config{}.shape_size, py::arg("seed") = 1,
      py::arg("fix") = std::vector<std::string>{}, py::arg("max_torque") = analysis::GaitLimits{}.max_torque,
      py::arg("max_multiplier") = analysis::GaitLimits{}.max_multiplier,
      py::arg("min_clearance") = analysis::GaitLimits{}.min_clearance,
      py::arg("settle_margin") = analysis::GaitLimits{}.settle_margin, py::arg("pareto") = std::vector<double>{},
      py::arg("threads") = 0,
      "The knee reference of least specific resistance, as `kneewalk optimize`: SLSQP and COBYLA from\n"
      "`starts` seeded starts (the first is `reference`), each optimum walked 100 steps to check its\n"
      "limits.\n\n"
      "params, reference: objects or dicts; slope [rad]; family: 'eq4' (Am, Tset, delta) or 'spline'\n"
      "(Tset and shape_size Bezier ordinates); objective: 'specific-resistance'; fix: eq4 parameters held\n"
      "at the reference's values ('Am', 'Tset', 'delta'); min_speed, max_torque, max_multiplier,\n"
      "min_clearance, settle_margin: the limits (--min-speed ...); seed: the starts' random numbers;\n"
      "pareto: least speeds [m/s] of the front (--pareto); threads as -j.\n\n"
      "Returns StudyResult: to_dict() is the `optimize --json` object (family, limits, paper, runs, best,\n"
      "agreement, pareto); `reference` is the ReferenceParams of the least-mu feasible optimum\n"
      "(SLSQP's, else COBYLA's; None when none is feasible) and `specific_resistance` its mu.");
}

}  // namespace kneewalk::python
