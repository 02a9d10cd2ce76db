// Walking speed against the foot radius (beyond the paper), as the figure stage speed_radius
// computes it.
#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "model/fields.hpp"
#include "study/speed_radius.hpp"

namespace kneewalk::python {

void bind_speed_radius(py::module_& m) {
  m.def(
      "speed_radius",
      [](double start, double stop, double step, const std::optional<BipedParams>& p,
         const std::optional<ReferenceParams>& r, const std::string& scuffing, double slope) {
        study::speed_radius::Config c;
        c.model = walker_inputs(p, r, scuffing, slope);
        c.from = checked("start", start, ValueDomain::between(0.0, 1.0));
        c.to = checked("stop", stop, ValueDomain::between(0.0, 1.0));
        c.step = checked("step", step, ValueDomain::positive());
        std::optional<study::speed_radius::Result> res;
        {
          py::gil_scoped_release unlocked;
          res = study::speed_radius::run(c, interrupt_progress());
        }
        int found = 0;
        for (const auto& pt : res->points) found += pt.gait.fp.converged;
        StudyResult out{"speed_radius",
                        std::to_string(res->points.size()) + " radii from " + format_number(start) + " to " +
                            format_number(stop) + " m, " + std::to_string(found) + " with a gait",
                        py::none(), json_to_python(study::speed_radius::sidecar(*res))};
        out.tables["speed_radius"] = dataset_to_dict(study::speed_radius::to_dataset(*res));
        return out;
      },
      py::arg("start") = study::speed_radius::Config{}.from, py::arg("stop") = study::speed_radius::Config{}.to,
      py::arg("step") = study::speed_radius::Config{}.step, py::arg("params") = py::none(),
      py::arg("reference") = py::none(), py::arg("scuffing") = "ends-step", py::kw_only(), py::arg("slope") = 0.0,
      "Walking speed against the foot radius R from start to stop by step [m], the reference kept, as the\n"
      "figure stage speed_radius (`kneewalk figure-data speed_radius`; its [speed_radius] from, to, step):\n"
      "each radius's period-1 gait by continuation from the one nearest the model's R.\n\n"
      "Returns StudyResult: tables['speed_radius'] (R, found, speed, step_period, step_length,\n"
      "specific_resistance, max_multiplier; NaN where no gait), meta its sidecar.");
}

}  // namespace kneewalk::python
