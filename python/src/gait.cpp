// The kneed biped's gait: fixed point, Poincaré map, walk and sampled trajectory, set up as
// `kneewalk fixed-point` and `kneewalk simulate` set them up: through the studies (src/study).
#include <cmath>
#include <cstdint>
#include <optional>
#include <nlohmann/json.hpp>

#include "analysis/gait.hpp"
#include "study/gait.hpp"
#include "study/trajectory.hpp"
#include "bindings.hpp"
#include "model/fields.hpp"

namespace kneewalk::python {

namespace {

using Model = sim::WalkerInputs;

// The keyword arguments every kneed-biped function takes, with their documentation.
#define MODEL_ARGS                                                                                      \
  py::arg("params") = py::none(), py::arg("reference") = py::none(), py::arg("scuffing") = "ends-step", \
  py::arg("slope") = 0.0
constexpr const char* kModelArgsDoc =
    "params: BipedParams or a dict of its keywords (default Table I); reference: ReferenceParams or a\n"
    "dict (default Am = 1.2, Tset = 0.8, delta = 0.2); scuffing: 'ends-step' (a swing foot below the\n"
    "ground mid-swing ends the step) or 'ignored' (Sections 6.2-6.3), as the CLI's --scuffing; slope:\n"
    "the ground's slope, downhill toward +x [rad], as --slope.";
constexpr const char* kDfcArgsDoc =
    "dfc_gain, dfc_state: delayed feedback control A_m,k = A_m + K (x_k - x_k-1) of the state\n"
    "'th1', 'dth1' or 'dth2' (clamped to +-0.3 rad), as --dfc-gain K --dfc-state; None or 0: none.";

py::array_t<double> state6(const sim::JointState& s) {
  return to_numpy(std::vector<double>{s.th[0], s.th[1], s.th[2], s.dth[0], s.dth[1], s.dth[2]});
}

struct Step {
  sim::StepResult step;
  analysis::GaitDescriptors descriptors;
};
Step describe_step(const BipedParams& p, const sim::StepResult& s) { return {s, analysis::describe(p, s)}; }

// The gait with the configuration that found it (its control is part of the JSON form).
struct Gait : study::gait::Result {};

// The dictionary `kneewalk fixed-point --json` prints: the library's one JSON form of a gait.
py::dict cli_json(const Gait& r) { return json_to_python(study::gait::sidecar(r)).cast<py::dict>(); }

py::dict simulate(const study::trajectory::Config& c) {
  checked_count("steps", c.steps, ValueDomain::count(1, 1e6));
  checked("rate", c.rate, {.lo = 0.0, .hi = 1e6, .lo_open = true});
  const double worst = study::trajectory::worst_rows(c);
  if (worst > study::trajectory::kMaxRows)
    throw std::invalid_argument("steps = " + std::to_string(c.steps) + " at rate = " + format_number(c.rate) +
                                " may give up to " + format_number(worst) + " rows, over the limit of " +
                                format_number(study::trajectory::kMaxRows));
  const auto& names = study::trajectory::kColumns;
  std::vector<std::vector<double>> cols(names.size());
  try {
    py::gil_scoped_release unlocked;
    study::trajectory::run(c, [&](std::span<const double> row) {
      for (std::size_t k = 0; k < row.size(); ++k) cols[k].push_back(row[k]);
    });
  } catch (const study::trajectory::WalkEnded& e) {
    throw WalkFailure(e.what(), e.outcome);
  }
  py::dict out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == "step" || names[k] == "phase")
      out[py::str(names[k])] = to_numpy(std::vector<std::int64_t>(cols[k].begin(), cols[k].end()));
    else
      out[py::str(names[k])] = to_numpy(std::move(cols[k]));
  }
  return out;
}

}  // namespace

void bind_gait(py::module_& m) {
  using analysis::GaitDescriptors;
  py::class_<GaitDescriptors>(m, "GaitDescriptors", "Descriptors of one step (Sections 5-6).")
      .def_readonly("step_period", &GaitDescriptors::step_period, "T [s]")
      .def_readonly("step_length", &GaitDescriptors::step_length, "hip advance per step, rolling included [m]")
      .def_readonly("speed", &GaitDescriptors::speed, "V = step length / T [m/s]")
      .def_readonly("specific_resistance", &GaitDescriptors::specific_resistance,
                    "specific resistance (the paper's mu, eq. (14))")
      .def_readonly("clearance", &GaitDescriptors::clearance, "swing-foot height when it passes the stance foot [m]")
      .def_readonly("min_clearance", &GaitDescriptors::min_clearance, "lowest mid-swing dip of the swing foot [m]")
      .def_readonly("knee_work", &GaitDescriptors::knee_work, "integral of |u_K (dtheta2 - dtheta3)| dt [J]")
      .def_readonly("impact_loss", &GaitDescriptors::impact_loss, "kinetic energy lost at heel strike [J]")
      .def_readonly("scuffed", &GaitDescriptors::scuffed, "the swing foot went below the ground mid-swing")
      .def(
          "to_dict",
          [](const GaitDescriptors& d) {
            return py::dict(py::arg("step_period") = d.step_period, py::arg("step_length") = d.step_length,
                            py::arg("speed") = d.speed, py::arg("specific_resistance") = d.specific_resistance,
                            py::arg("clearance") = d.clearance, py::arg("min_clearance") = d.min_clearance,
                            py::arg("knee_work") = d.knee_work, py::arg("impact_loss") = d.impact_loss,
                            py::arg("scuffed") = d.scuffed);
          },
          "{name: value} of every descriptor.")
      .def("__repr__", [](const GaitDescriptors& d) {
        return "GaitDescriptors(step_period=" + format_number(d.step_period) +
               ", step_length=" + format_number(d.step_length) + ", speed=" + format_number(d.speed) +
               ", specific_resistance=" + format_number(d.specific_resistance) + ", ...)";
      });

  py::class_<Step>(m, "StepResult", "One step of the hybrid simulator from a post-impact state.")
      .def_property_readonly(
          "outcome", [](const Step& s) { return s.step.outcome; }, "Outcome of the step")
      .def_property_readonly(
          "duration", [](const Step& s) { return s.step.duration; },
          "step period T for a walked step; the time of failure otherwise [s]")
      .def_property_readonly(
          "start", [](const Step& s) { return state6(s.step.start); },
          "[theta1 theta2 theta3 dtheta1 dtheta2 dtheta3] just after the previous heel strike")
      .def_property_readonly(
          "before_impact", [](const Step& s) { return state6(s.step.before_impact); },
          "the state just before this step's heel strike (or at the failure)")
      .def_property_readonly(
          "next",
          [](const Step& s) -> std::optional<Vec3> {
            if (s.step.outcome != sim::Outcome::Walked) return std::nullopt;
            return sim::to_section(s.step.next);
          },
          "post-impact section state (theta1, dtheta1, dtheta2) after the step; None unless walked")
      .def_property_readonly(
          "knee_lock_loss", [](const Step& s) { return s.step.knee_lock_loss; },
          "kinetic energy lost at the knee lock [J]")
      .def_property_readonly(
          "descriptors", [](const Step& s) { return s.descriptors; }, "GaitDescriptors")
      .def("__repr__", [](const Step& s) {
        return "StepResult(outcome=" + std::string(sim::to_string(s.step.outcome)) +
               ", duration=" + format_number(s.step.duration) + ")";
      });

  py::class_<Gait>(m, "GaitFixedPoint", "The period-1 gait on the post-impact section (theta1, dtheta1, dtheta2).")
      .def_property_readonly(
          "section", [](const Gait& r) -> Vec3 { return r.gait.fp.x; }, "the fixed point (theta1, dtheta1, dtheta2)")
      .def_property_readonly(
          "state", [](const Gait& r) { return state6(sim::from_section(r.gait.fp.x)); },
          "[theta1 theta2 theta3 dtheta1 dtheta2 dtheta3] just after heel strike")
      .def_property_readonly(
          "multipliers",
          [](const Gait& r) { return to_numpy(std::vector<std::complex<double>>(r.gait.fp.multipliers)); },
          "Floquet multipliers (complex), largest modulus first")
      .def_property_readonly(
          "jacobian", [](const Gait& r) -> Eigen::Matrix3d { return r.gait.fp.jacobian; },
          "Jacobian of the Poincare map at the fixed point: the sensitivities of the next "
          "post-impact state to this one (exact: variational equations with saltation)")
      .def_property_readonly(
          "sensitivities",
          [](const Gait& r) -> py::object {
            if (!r.sensitivities) return py::none();
            const auto& sv = *r.sensitivities;
            py::dict d;
            d["parameters"] = py::make_tuple("Am", "Tset", "delta");
            d["fixed_point"] = Eigen::Matrix3d(sv.fixed_point);
            for (auto [name, rowv] : {std::pair{"step_period", &sv.step_period},
                                      {"step_length", &sv.step_length},
                                      {"speed", &sv.speed},
                                      {"specific_resistance", &sv.specific_resistance},
                                      {"clearance", &sv.clearance}})
              d[name] = Eigen::Vector3d(rowv->transpose());
            return d;
          },
          "With fixed_point(sensitivities=True): a dict of derivatives in parameters (Am, Tset, delta):\n"
          "fixed_point (3x3, rows theta1, dtheta1, dtheta2) and step_period, step_length, speed,\n"
          "specific_resistance, clearance (3 each); None otherwise")
      .def_property_readonly(
          "spectral_radius", [](const Gait& r) { return r.gait.fp.spectral_radius(); }, "largest |multiplier|")
      .def_property_readonly(
          "stable", [](const Gait& r) { return r.gait.fp.stable(); }, "spectral radius below 1")
      .def_property_readonly(
          "iterations", [](const Gait& r) { return r.gait.fp.iterations; }, "Newton iterations")
      .def_property_readonly(
          "residual", [](const Gait& r) { return r.gait.fp.residual; }, "|P(x) - x|")
      .def_property_readonly(
          "descriptors", [](const Gait& r) { return r.descriptors; },
          "GaitDescriptors of the step from the fixed point")
      .def_property_readonly(
          "controlled_multipliers",
          [](const Gait& r) -> py::object {
            if (!r.config.control) return py::none();
            return to_numpy(std::vector<std::complex<double>>(r.controlled_multipliers));
          },
          "With dfc_gain: the multipliers of the controlled (augmented) map, largest modulus first; None otherwise")
      .def("to_dict", &cli_json, "The object `kneewalk fixed-point --json` prints, with the same keys and values.")
      .def("__repr__", [](const Gait& r) {
        const Vec3& x = r.gait.fp.x;
        return "GaitFixedPoint(section=[" + format_number(x[0]) + ", " + format_number(x[1]) + ", " +
               format_number(x[2]) + "], spectral_radius=" + format_number(r.gait.fp.spectral_radius()) +
               (r.config.control && !r.controlled_multipliers.empty()
                    ? ", controlled_spectral_radius=" + format_number(std::abs(r.controlled_multipliers[0]))
                    : std::string()) +
               ", step_period=" + format_number(r.descriptors.step_period) + ")";
      });

  m.def(
      "paper_fixed_point", [] { return analysis::paper_fixed_point(); },
      "The printed fixed point of Section 6.3 on the section (theta1, dtheta1, dtheta2).");

  m.def(
      "fixed_point",
      [](const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r, const std::string& scuffing,
         double slope, const std::optional<Vec3>& guess, int settle, bool sensitivities,
         const std::optional<double>& dfc_gain, const std::string& dfc_state) {
        Gait g;
        g.config = {.model = walker_inputs(p, r, scuffing, slope),
                    .guess = guess,
                    .settle = static_cast<int>(checked_count("settle", settle, ValueDomain::count(0, 1e6))),
                    .sensitivities = sensitivities,
                    .control = dfc_arg(dfc_gain, dfc_state)};
        try {
          py::gil_scoped_release unlocked;
          static_cast<study::gait::Result&>(g) = study::gait::run(g.config);
        } catch (const study::gait::NoGait& e) {
          throw WalkFailure(e.what(), e.outcome);
        }
        return g;
      },
      MODEL_ARGS, py::kw_only(), py::arg("guess") = py::none(), py::arg("settle") = study::gait::Config{}.settle,
      py::arg("sensitivities") = false, py::arg("dfc_gain") = py::none(), py::arg("dfc_state") = "th1",
      (std::string(
           "The period-1 gait by Newton's method from `guess` (default paper_fixed_point()); when\n"
           "Newton fails there, after walking `settle` steps. As `kneewalk fixed-point`; with\n"
           "sensitivities=True also the derivatives in (Am, Tset, delta) of the fixed point and of T,\n"
           "step length, speed, specific resistance and clearance (exact, by the implicit-function theorem), as\n"
           "`kneewalk fixed-point --sensitivities`.\n\n") +
       kModelArgsDoc + "\n" + kDfcArgsDoc +
       "\n\nReturns GaitFixedPoint (to_dict() is `fixed-point --json`); raises WalkError when there is no gait.")
          .c_str());

  m.def(
      "poincare_map",
      [](const Vec3& x, const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r,
         const std::string& scuffing, double slope) {
        const Model mdl = walker_inputs(p, r, scuffing, slope);
        const sim::Walker w(mdl.params, mdl.ref, mdl.sim());
        py::gil_scoped_release unlocked;
        return describe_step(mdl.params, analysis::poincare_map(w, x).step);
      },
      py::arg("x"), MODEL_ARGS,
      (std::string("One step from the post-impact section state x = (theta1, dtheta1, dtheta2).\n\n") + kModelArgsDoc +
       "\n\nReturns StepResult; its `next` is the map's value (None unless walked).")
          .c_str());

  m.def(
      "walk",
      [](const Vec3& x, int steps, const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r,
         const std::string& scuffing, double slope) {
        checked_count("steps", steps, ValueDomain::count(1, 1e6));
        const Model mdl = walker_inputs(p, r, scuffing, slope);
        const sim::Walker w(mdl.params, mdl.ref, mdl.sim());
        sim::WalkResult res;
        {
          py::gil_scoped_release unlocked;
          res = sim::walk(w, sim::from_section(x), steps);
        }
        std::vector<Step> out;
        for (const auto& s : res.steps) out.push_back(describe_step(mdl.params, s));
        return out;
      },
      py::arg("x"), py::arg("steps"), MODEL_ARGS,
      (std::string("Walks up to `steps` steps from the post-impact section state x; stops at the first\n"
                   "failed step, which is the last in the list (check its outcome).\n\n") +
       kModelArgsDoc + "\n\nReturns a list of StepResult.")
          .c_str());

  m.def(
      "simulate",
      [](int steps, double rate, const std::optional<Vec3>& init, const std::optional<BipedParams>& p,
         const std::optional<ReferenceParams>& r, const std::string& scuffing, double slope, double terrain_sigma,
         std::uint64_t seed, const std::optional<double>& dfc_gain, const std::string& dfc_state) {
        return simulate({.model = walker_inputs(p, r, scuffing, slope),
                         .steps = steps,
                         .rate = rate,
                         .init = init,
                         .terrain_sigma = checked("terrain_sigma", terrain_sigma, ValueDomain::between(0.0, 0.2)),
                         .seed = seed,
                         .control = dfc_arg(dfc_gain, dfc_state)});
      },
      py::arg("steps") = study::trajectory::Config{}.steps, py::arg("rate") = study::trajectory::Config{}.rate,
      py::arg("init") = py::none(), MODEL_ARGS, py::kw_only(), py::arg("terrain_sigma") = 0.0,
      py::arg("seed") = study::trajectory::Config{}.seed, py::arg("dfc_gain") = py::none(),
      py::arg("dfc_state") = "th1",
      (std::string("A trajectory sampled every 1/rate s at exact times on the dense output, as\n"
                   "`kneewalk simulate --steps N --rate HZ --init th1,dth1,dth2` (init default: the paper's\n"
                   "fixed point). On rough ground (terrain_sigma > 0, as --terrain-sigma) step k lands\n"
                   "h_k ~ N(0, terrain_sigma^2) above its stance level, the heights of terrain walk 0 of `seed`.\n\n") +
       kModelArgsDoc + "\n" + kDfcArgsDoc +
       "\n\nReturns {column: 1-D array} with the CLI's columns: t, step, phase, theta1..3, dtheta1..3,\n"
       "energy, torque, clearance, knee_angle, hip_x, hip_z, hip_swing_com. The arrays own the\n"
       "simulator's buffers (no copy). Raises WalkError when a step fails, as the CLI does.")
          .c_str());
}

}  // namespace kneewalk::python
