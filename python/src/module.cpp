// The `kneewalk` Python module: enums, the exception, the dataset conversion and the module's
// documentation; the parts are bound in params.cpp, gait.cpp, studies.cpp, other_models.cpp.
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/parallel.hpp"
#include "bindings.hpp"
#include "io/build_info.hpp"
#include "model/fields.hpp"
#include "study/field_error.hpp"

namespace kneewalk::python {

namespace {

py::object& outcome_type() {
  static py::object t;
  return t;
}
py::object& basin_class_type() {
  static py::object t;
  return t;
}

// A real enum.IntEnum (iteration, Outcome["FELL"], Outcome(1)) whose str() is the library's label,
// the word the CLI and the datasets print ("stepped-back").
template <class E, class Members = std::initializer_list<std::pair<const char*, E>>>
py::object make_enum(py::module_& m, const char* name, const char* doc, const Members& members) {
  py::list items;
  for (const auto& [n, e] : members) items.append(py::make_tuple(n, static_cast<int>(e)));
  py::object cls = py::module_::import("enum").attr("IntEnum")(name, items, py::arg("module") = m.attr("__name__"));
  cls.attr("__doc__") = doc;
  cls.attr("__str__") = py::cpp_function(
      [](py::object self) { return std::string(to_string(static_cast<E>(self.attr("value").cast<int>()))); },
      py::is_method(cls), "The library's label, as the CLI and the datasets write it.");
  m.attr(name) = cls;
  return cls;
}

// Ctrl-C during a long call: the studies run with the GIL released, so the interpreter's handler
// only notes the signal. The loop's calling thread takes the GIL back briefly, at most every
// 50 ms, to run it; KeyboardInterrupt then stops the loop (analysis::parallel_for).
void check_python_signals() {
  thread_local auto last = std::chrono::steady_clock::now();
  const auto now = std::chrono::steady_clock::now();
  if (now - last < std::chrono::milliseconds(50)) return;
  last = now;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

// Every sim::Outcome, named after its label ("stepped-back": STEPPED_BACK): the enum can miss
// none, since to_string gives "unknown" only past the last one.
std::vector<std::pair<std::string, sim::Outcome>> outcome_members() {
  std::vector<std::pair<std::string, sim::Outcome>> members;
  for (int k = 0;; ++k) {
    const auto o = static_cast<sim::Outcome>(k);
    std::string name(sim::to_string(o));
    if (name == "unknown") return members;
    for (char& c : name) c = c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    members.emplace_back(name, o);
  }
}

}  // namespace

namespace {
// A config field's keyword: the grids' ends are start and stop here, as in range().
std::string keyword_of(const std::string& field) {
  if (field == "from") return "start";
  if (field == "to") return "stop";
  return field;
}
}  // namespace

study::Progress interrupt_progress() {
  // Only the calling thread checks: a worker taking the GIL could wait on a caller that holds it.
  return {.begin = {}, .advance = [caller = std::this_thread::get_id()] {
            if (std::this_thread::get_id() == caller) check_python_signals();
          }};
}

py::handle outcome_enum() { return outcome_type(); }
py::handle basin_class_enum() { return basin_class_type(); }

py::object json_to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

SweptGrid swept_grid(double start, double stop, double step, const std::vector<double>& radii) {
  const SweptGrid g{checked("start", start, {}), checked("stop", stop, {}),
                    checked("step", step, ValueDomain::positive())};
  if (!(g.to >= g.from))
    throw std::invalid_argument("stop = " + format_number(stop) + " is below start = " + format_number(start));
  if (radii.empty()) throw std::invalid_argument("radii: expected at least one foot radius");
  return g;
}

unsigned threads_of(int threads) {
  return analysis::thread_count(checked_count("threads", threads, ValueDomain::count(0, 1024)));
}

sim::WalkerInputs walker_inputs(const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r,
                                const std::string& scuffing, double slope) {
  sim::WalkerInputs in{p.value_or(BipedParams{}), r.value_or(ReferenceParams{}), scuffing_arg(scuffing)};
  in.params.slope = slope;
  in.params.validate();  // the slope's range, in the model's words
  return in;
}

std::optional<analysis::dfc::Control> dfc_arg(const std::optional<double>& gain, const std::string& state) {
  const auto s = analysis::dfc::parse_feedback(state);
  if (!s) throw std::invalid_argument("dfc_state = '" + state + "': expected 'th1', 'dth1' or 'dth2'");
  if (!gain || *gain == 0.0) return std::nullopt;
  analysis::dfc::Control c;
  c.gain = checked("dfc_gain", *gain, ValueDomain{});
  c.state = *s;
  return c;
}

namespace {
py::object deep_copy(const py::handle& o) { return py::module_::import("copy").attr("deepcopy")(o); }
// A convenient attribute, else a key of the JSON object, else of the sidecar; nullopt when none has it.
std::optional<py::object> key_of(const StudyResult& r, const std::string& key) {
  if (r.extras.contains(key)) return r.extras[py::str(key)];
  for (const py::object& o : {r.json, r.meta})
    if (!o.is_none() && o.cast<py::dict>().contains(key)) return deep_copy(o[py::str(key)]);
  return std::nullopt;
}
}  // namespace

void bind_result(py::module_& m) {
  py::class_<StudyResult>(
      m, "StudyResult",
      "The result of a study: `study` names it (the CLI command or figure stage). to_dict() is the\n"
      "object the CLI's --json prints; a study without --json (the figure stages) gives\n"
      "{'tables': {name: {column: array}}, 'meta': sidecar}. Keys of the JSON object (else of the\n"
      "sidecar) read as attributes (r.radius); r['name'] is a column of the first table, else a key.")
      .def_readonly("study", &StudyResult::study, "the CLI command or figure stage this is the result of")
      .def_property_readonly(
          "meta", [](const StudyResult& r) { return deep_copy(r.meta); },
          "the sidecar the CLI writes beside the datasets (None without datasets)")
      .def_property_readonly(
          "tables", [](const StudyResult& r) { return py::dict(r.tables); },
          "{name: {column: array}}: the datasets' columns, as the CLI's CSV (empty without)")
      .def(
          "to_dict",
          [](const StudyResult& r) -> py::object {
            if (!r.json.is_none()) return deep_copy(r.json);
            return py::dict(py::arg("tables") = py::dict(r.tables), py::arg("meta") = deep_copy(r.meta));
          },
          "The CLI's --json object; without one, {'tables': ..., 'meta': ...}.")
      .def(
          "__getitem__",
          [](const StudyResult& r, const std::string& key) -> py::object {
            for (const auto& [name, table] : r.tables) {
              const py::dict first = py::reinterpret_borrow<py::dict>(table);
              if (first.contains(key)) return first[py::str(key)];
              break;
            }
            if (auto v = key_of(r, key)) return *v;
            throw py::key_error(key);
          },
          "A column of the first table, else a key of the JSON object or the sidecar.")
      .def(
          "__getattr__",
          [](const StudyResult& r, const std::string& key) -> py::object {
            if (auto v = key_of(r, key)) return *v;
            throw py::attribute_error("StudyResult (" + r.study + ") has no attribute '" + key + "'");
          },
          "A key of the JSON object, else of the sidecar.")
      .def("__repr__", [](const StudyResult& r) { return "StudyResult(" + r.study + ": " + r.headline + ")"; });
}

py::dict dataset_to_dict(const io::Dataset& d) {
  py::dict out;
  for (std::size_t c = 0; c < d.columns().size(); ++c) {
    std::vector<double> numbers(d.rows());
    bool numeric = true;
    for (std::size_t r = 0; r < d.rows() && numeric; ++r) {
      const std::string& s = d.cell(r, c);
      char* end = nullptr;
      numbers[r] = s.empty() ? NAN : std::strtod(s.c_str(), &end);
      numeric = s.empty() || *end == '\0';
    }
    if (numeric) {
      out[py::str(d.columns()[c])] = to_numpy(std::move(numbers));
      continue;
    }
    py::list text;
    for (std::size_t r = 0; r < d.rows(); ++r) text.append(d.cell(r, c));
    out[py::str(d.columns()[c])] = py::module_::import("numpy").attr("array")(text, py::arg("dtype") = "str");
  }
  return out;
}

}  // namespace kneewalk::python

PYBIND11_MODULE(kneewalk, m) {
  using namespace kneewalk;
  using namespace kneewalk::python;
  m.doc() = R"doc(Kneed biped walking by parametric excitation (Harata, Asano et al., Robotica).

The C++ library behind the `kneewalk` command line, called exactly as the command line calls it,
so every number here is the command line's to the last bit.

Parameters (validated on construction; a bad value raises ValueError naming the parameter;
every params= / reference= argument also takes a plain dict of the class's keywords):
    BipedParams          Table I: masses, segment lengths, foot radius R, g (l = a2 + a3 unless given)
    ReferenceParams      eq. (4): knee flexion amplitude Am, settling time Tset, delay delta; or
                         shape=[...], the Bezier ordinates of the flexion
    TelescopicParams, TelescopicReference   the telescopic-leg biped of Figs. 3-4

The gait (Sections 5-6); `slope` [rad] as the CLI's --slope, dfc_gain/dfc_state as --dfc-gain:
    paper_fixed_point()  the printed post-impact state (theta1, dtheta1, dtheta2)
    fixed_point(...)     the period-1 gait (`kneewalk fixed-point`): state, multipliers, descriptors
    poincare_map(x, ...) one step from a post-impact state -> StepResult (outcome, next, ...)
    walk(x, steps, ...)  several steps -> list of StepResult
    simulate(...)        sampled trajectory (`kneewalk simulate`), on rough ground with terrain_sigma

Studies, named as the CLI's commands (threads; the GIL is released while they run; the numbers
do not depend on the thread count). Each result has to_dict(): the command's --json object, or
a dataset's columns with its sidecar:
    sweep(param, start, stop, step, ...)   Figs. 12-14 (`kneewalk sweep`) -> SweepResult
    basin(slice, res, ...)                 Fig. 15 (`kneewalk basin`): slices a, b, c or the volume
    basin_points(points, ...)              classify any (n, 3) array of post-impact states
    basin_ball(...)                        the largest ball in the basin (`kneewalk basin-ball`)
    optimize(...)                          least specific resistance (`kneewalk optimize`)
    gsn(...)                               gait sensitivity norm (`kneewalk gsn`)
    mfpt(sigma, ...), mfpt_markov(sigma, ...)   mean first-passage time: Monte Carlo
                                           (`kneewalk mfpt`) and the Markov chain
    orbit(...)                             orbit diagram and Newton cascade (figure stage orbit_am)
    dfc_region(...), dfc_compare(...), dfc_basin(...)   delayed feedback control (figure
                                           stages dfc_*)

Rendering (kneewalk.renderers: whether this build has the renderers; without, these raise):
    figure(id, out_dir)   a figure's datasets and PNG/PDF/SVG, as figure-data + figure-render
    video(path, ...)      an MP4 of the gait, the double pendulum or the telescopic biped

Other models:
    telescopic_fixed_point(...), telescopic_simulate(...), telescopic_spec(path)
    double_pendulum(...)   Section 4's double pendulum (Figs. 6-8)

Enums: Outcome (how a step ended), BasinClass (what became of an initial condition).
Errors: ValueError for impossible parameters or options; WalkError (a RuntimeError) when a walk
or a gait search ends in a failed step, with the Outcome in its `outcome` attribute.
)doc";
  analysis::set_interrupt_check(&check_python_signals);
  m.attr("__version__") = kneewalk::build::version();
  m.attr("commit") = kneewalk::build::commit();

  outcome_type() = make_enum<sim::Outcome>(
      m, "Outcome",
      "How a step ended (sim::Outcome). str() gives the label the CLI and datasets print.\n\n"
      "WALKED: heel strike after Tset with the swing foot ahead; FELL: stance leg past horizontal;\n"
      "STEPPED_BACK: the stance leg stopped and turned back; SETTLING_TIME_VIOLATED: the swing foot\n"
      "reached the ground ahead before Tset; SCUFFED: the swing foot went below the ground mid-swing\n"
      "(when that ends a step); NO_HEEL_STRIKE: no heel strike within the time limit;\n"
      "INTEGRATION_STALLED: the integrator reached its work bound first (e.g. a non-finite state).",
      outcome_members());
  using analysis::BasinClass;
  basin_class_type() =
      make_enum<BasinClass>(m, "BasinClass",
                            "What became of an initial condition in the basin study (analysis::BasinClass): BASIN\n"
                            "converged to the fixed point; the failures of Outcome; OTHER_GAIT another periodic gait;\n"
                            "NOT_CONVERGED walked max_steps steps without settling. str() gives the dataset's label.",
                            {{"BASIN", BasinClass::Basin},
                             {"FELL", BasinClass::Fell},
                             {"STEPPED_BACK", BasinClass::SteppedBack},
                             {"SETTLING_TIME_VIOLATED", BasinClass::SettlingTimeViolated},
                             {"SCUFFED", BasinClass::Scuffed},
                             {"NO_HEEL_STRIKE", BasinClass::NoHeelStrike},
                             {"OTHER_GAIT", BasinClass::OtherGait},
                             {"NOT_CONVERGED", BasinClass::NotConverged}});

  static py::exception<WalkFailure> walk_error(m, "WalkError", PyExc_RuntimeError);
  walk_error.doc() =
      "A walk or a gait search ended in a failed step; `outcome` is the Outcome (WALKED when the\n"
      "steps were walked but Newton's method did not converge).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const study::FieldError& e) {
      PyErr_SetString(PyExc_ValueError, e.worded(keyword_of).c_str());
    } catch (const WalkFailure& e) {
      // py::exception's own operator() only sets the error; calling the class makes an instance.
      py::object err = py::handle(walk_error.ptr())(e.what());
      err.attr("outcome") = e.outcome;
      PyErr_SetObject(walk_error.ptr(), err.ptr());
    }
  });

  bind_result(m);
  bind_params(m);
  bind_gait(m);
  bind_studies(m);
  bind_terrain(m);
  bind_optimize(m);
  bind_bifurcation(m);
  bind_speed_radius(m);
  bind_render(m);
  bind_other_models(m);
}
