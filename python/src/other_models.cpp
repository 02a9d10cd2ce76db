// The telescopic-leg biped of Figs. 3-4 and Section 4's double pendulum (Figs. 6-8), set up as
// their figures set them up (src/compute/fig04_data.cpp, fig06_data.cpp).
#include <cmath>
#include <numbers>
#include <optional>

#include "analysis/fixed_point.hpp"
#include "bindings.hpp"
#include "spec/spec.hpp"
#include "analysis/telescopic_gait.hpp"
#include "study/pendulum.hpp"
#include "compute/telescopic_config.hpp"
#include "study/telescopic.hpp"
#include "model/fields.hpp"
#include "sim/double_pendulum.hpp"

namespace kneewalk::python {

namespace {

struct TelescopicGait {
  analysis::FixedPoint<3> fp;
  sim::TelescopicStep step;  // from the fixed point
};

study::telescopic::Setup setup_of(const std::optional<TelescopicParams>& p,
                                  const std::optional<TelescopicReference>& r) {
  study::telescopic::Setup s;
  if (p) s.params = *p;
  if (r) s.ref = *r;
  // The one condition between the two objects, as figures::telescopic_setup checks it.
  if (!(s.ref.Am < s.params.b1))
    throw ParameterError("invalid parameter Am = " + format_number(s.ref.Am) +
                         ": must stay below b1 = " + format_number(s.params.b1) + " (the mass would pass the hip)");
  return s;
}

// Columns of a sampled trajectory, as zero-copy views into one buffer of samples: each column is
// the array of one struct member, strided by the struct's size.
template <class S>
py::array_t<double> column(const py::capsule& owner, const std::vector<S>& samples, const double* first) {
  return py::array_t<double>({static_cast<py::ssize_t>(samples.size())}, {static_cast<py::ssize_t>(sizeof(S))}, first,
                             owner);
}

}  // namespace

void bind_other_models(py::module_& m) {
  py::class_<TelescopicGait>(m, "TelescopicGait", "The telescopic biped's period-1 gait (Fig. 4).")
      .def_property_readonly(
          "section", [](const TelescopicGait& g) -> Vec3 { return g.fp.x; },
          "the fixed point on the post-impact section (theta1, dtheta1, dtheta2)")
      .def_property_readonly(
          "multipliers",
          [](const TelescopicGait& g) { return to_numpy(std::vector<std::complex<double>>(g.fp.multipliers)); },
          "Floquet multipliers (complex), largest modulus first")
      .def_property_readonly(
          "jacobian", [](const TelescopicGait& g) -> Eigen::Matrix3d { return g.fp.jacobian; },
          "Jacobian of the step map at the fixed point")
      .def_property_readonly(
          "stable", [](const TelescopicGait& g) { return g.fp.stable(); }, "spectral radius below 1")
      .def_property_readonly(
          "residual", [](const TelescopicGait& g) { return g.fp.residual; }, "|P(x) - x|")
      .def_property_readonly(
          "step_period", [](const TelescopicGait& g) { return g.step.duration; }, "T [s]")
      .def_property_readonly(
          "step_length", [](const TelescopicGait& g) { return g.step.step_length; }, "hip advance per step [m]")
      .def_property_readonly(
          "speed", [](const TelescopicGait& g) { return g.step.step_length / g.step.duration; }, "[m/s]")
      .def_property_readonly(
          "pumping_work", [](const TelescopicGait& g) { return g.step.pumping_work; },
          "integral of u db2/dt over the step [J]")
      .def_property_readonly(
          "impact_loss", [](const TelescopicGait& g) { return g.step.impact_loss; },
          "kinetic energy lost at heel strike [J]")
      .def("__repr__", [](const TelescopicGait& g) {
        return "TelescopicGait(section=[" + format_number(g.fp.x[0]) + ", " + format_number(g.fp.x[1]) + ", " +
               format_number(g.fp.x[2]) + "], step_period=" + format_number(g.step.duration) + ")";
      });

  m.def(
      "telescopic_spec",
      [](const std::string& path) {
        const figures::Spec spec = figures::Spec::load(path);
        const study::telescopic::Setup s = figures::telescopic_setup(spec);
        const auto start = spec.numbers("simulation.start");
        if (start.size() != 3) throw std::invalid_argument(path + ": simulation.start needs th1, dth1, dth2");
        return py::make_tuple(s.params, s.ref, Vec3(start[0], start[1], start[2]));
      },
      py::arg("path") = "paper/specs/fig04.toml",
      "The telescopic biped of a figure spec (the assumed parameters of the file its `parameters` key\n"
      "names, paper/telescopic.toml for Fig. 4): (TelescopicParams, TelescopicReference, start), start\n"
      "being the spec's Newton guess (theta1, dtheta1, dtheta2). Paths are relative to the current folder.");

  m.def(
      "telescopic_fixed_point",
      [](const Vec3& guess, const std::optional<TelescopicParams>& p, const std::optional<TelescopicReference>& r) {
        const study::telescopic::Setup s = setup_of(p, r);
        TelescopicGait g;
        sim::Outcome failure = sim::Outcome::Walked;  // at Newton's last iterate, as analysis::find_gait
        {
          py::gil_scoped_release unlocked;
          const sim::TelescopicWalker w = study::telescopic::walker(s);
          g.fp = analysis::find_telescopic_gait(w, guess);
          if (g.fp.converged)
            g.step = w.step(sim::telescopic_from_section(g.fp.x));
          else
            failure = w.step(sim::telescopic_from_section(g.fp.iterations > 1 ? g.fp.x : guess)).outcome;
        }
        if (!g.fp.converged)
          throw WalkFailure(
              "no telescopic gait near the guess: " +
                  std::string(failure == sim::Outcome::Walked ? "Newton did not converge" : sim::to_string(failure)),
              failure);
        return g;
      },
      py::arg("guess"), py::arg("params") = py::none(), py::arg("reference") = py::none(),
      "The telescopic biped's period-1 gait by Newton from guess = (theta1, dtheta1, dtheta2), with the\n"
      "walker of Fig. 4. For Fig. 4's gait: p, r, start = telescopic_spec(); telescopic_fixed_point(start, p, r).\n"
      "Raises WalkError when Newton does not converge.");

  m.def(
      "telescopic_simulate",
      [](const Vec3& init, int steps, double rate, const std::optional<TelescopicParams>& p,
         const std::optional<TelescopicReference>& r) {
        checked_count("steps", steps, ValueDomain::count(1, 1e6));
        checked("rate", rate, {.lo = 0.0, .hi = 1e6, .lo_open = true});
        const study::telescopic::Setup s = setup_of(p, r);
        std::vector<double> t, th1, th2, dth1, dth2, b2, db2, energy, force, clearance;
        std::vector<std::int64_t> step;
        sim::TelescopicSampler sampler;
        sampler.dt = 1.0 / rate;
        sampler.emit = [&](const sim::TelescopicSample& x) {
          t.push_back(x.t);
          step.push_back(x.step);
          th1.push_back(x.state.th[0]);
          th2.push_back(x.state.th[1]);
          dth1.push_back(x.state.dth[0]);
          dth2.push_back(x.state.dth[1]);
          b2.push_back(x.b.b);
          db2.push_back(x.b.db);
          energy.push_back(x.energy);
          force.push_back(x.force);
          clearance.push_back(x.clearance);
        };
        sim::TelescopicWalk walk;
        {
          py::gil_scoped_release unlocked;
          walk = sim::walk(study::telescopic::walker(s), sim::telescopic_from_section(init), steps, &sampler);
        }
        if (walk.outcome != sim::Outcome::Walked)
          throw WalkFailure("the walk ended at step " + std::to_string(walk.steps.size()) + ": " +
                                std::string(sim::to_string(walk.outcome)),
                            walk.outcome);
        py::dict out;
        out["t"] = to_numpy(std::move(t));
        out["step"] = to_numpy(std::move(step));
        out["theta1"] = to_numpy(std::move(th1));
        out["theta2"] = to_numpy(std::move(th2));
        out["dtheta1"] = to_numpy(std::move(dth1));
        out["dtheta2"] = to_numpy(std::move(dth2));
        out["b2"] = to_numpy(std::move(b2));
        out["db2"] = to_numpy(std::move(db2));
        out["energy"] = to_numpy(std::move(energy));
        out["force"] = to_numpy(std::move(force));
        out["clearance"] = to_numpy(std::move(clearance));
        return out;
      },
      py::arg("init"), py::arg("steps") = 4, py::arg("rate") = 500.0, py::arg("params") = py::none(),
      py::arg("reference") = py::none(),
      "The telescopic biped walked `steps` steps from the post-impact state init, sampled every 1/rate s:\n"
      "{column: array} with t, step, theta1, theta2, dtheta1, dtheta2, b2, db2 (swing-leg mass position\n"
      "and rate), energy, force (actuator force along the leg), clearance. Raises WalkError on a failed step.");

  m.def(
      "double_pendulum",
      [](double theta0, double t_end, double dt, const std::optional<BipedParams>& p,
         const std::optional<ReferenceParams>& r) {
        checked("theta0", theta0, ValueDomain::between(-std::numbers::pi, std::numbers::pi));
        checked("t_end", t_end, {.lo = 0.0, .hi = 1e4, .lo_open = true});
        checked("dt", dt, {.lo = 0.0, .hi = t_end, .lo_open = true});
        if (t_end / dt > 1e7)
          throw std::invalid_argument("t_end / dt = " + format_number(t_end / dt) + " samples, over 1e7");
        study::pendulum::Config c;
        c.theta0 = theta0;
        c.t_end = t_end;
        c.dt = dt;
        if (p) c.params = *p;
        if (r) c.ref = *r;
        auto* run = new sim::PendulumRun;
        py::capsule owner(run, [](void* x) { delete static_cast<sim::PendulumRun*>(x); });
        {
          py::gil_scoped_release unlocked;
          *run = study::pendulum::run(c).run;
        }
        const auto& s = run->samples;
        py::dict out;  // dt <= t_end: at least the samples at 0 and dt
        out["t"] = column(owner, s, &s[0].t);
        out["theta2"] = column(owner, s, &s[0].th2);
        out["theta3"] = column(owner, s, &s[0].th3);
        out["dtheta2"] = column(owner, s, &s[0].dth2);
        out["dtheta3"] = column(owner, s, &s[0].dth3);
        out["energy"] = column(owner, s, &s[0].energy);
        out["torque"] = column(owner, s, &s[0].torque);
        out["pivot_to_com"] = column(owner, s, &s[0].pivot_to_com);
        out["energy_start"] = run->energy_start;
        out["energy_at_lock"] = run->energy_at_lock;
        out["knee_lock_loss"] = run->knee_lock_loss;
        out["energy_end"] = run->energy_end;
        return out;
      },
      py::arg("theta0") = study::pendulum::Config{}.theta0, py::arg("t_end") = study::pendulum::Config{}.t_end,
      py::arg("dt") = study::pendulum::Config{}.dt, py::arg("params") = py::none(), py::arg("reference") = py::none(),
      "Section 4's double pendulum (the swing leg on a fixed pivot) from rest at theta2 = theta3 = theta0,\n"
      "knee bent by eq. (3) until Tset, then locked; sampled every dt up to t_end. Defaults are Fig. 6's\n"
      "(reference Am = 1.2, Tset = 1.0, delta = 0). Returns {column: array} (t, theta2, theta3, dtheta2,\n"
      "dtheta3, energy, torque, pivot_to_com; strided views into the simulator's samples, no copy) plus\n"
      "the floats energy_start, energy_at_lock, knee_lock_loss, energy_end.");
}

}  // namespace kneewalk::python
