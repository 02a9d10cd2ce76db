#pragma once
// Shared pieces of the `kneewalk` Python module: NumPy arrays that own C++ buffers (no copy on
// the way out), the typed step outcome as a real Python enum, and the binders of each part.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <nlohmann/json_fwd.hpp>

#include "analysis/basin.hpp"
#include "analysis/dfc.hpp"
#include "study/basin.hpp"
#include "study/progress.hpp"
#include "io/dataset.hpp"
#include "model/telescopic_biped.hpp"
#include "sim/hybrid.hpp"
#include "sim/walker.hpp"

namespace kneewalk::python {

namespace py = pybind11;

// A 1-D array viewing the vector's buffer, which the array then owns (freed with it).
template <class T>
py::array_t<T> to_numpy(std::vector<T>&& v) {
  auto* owned = new std::vector<T>(std::move(v));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(static_cast<py::ssize_t>(owned->size()), owned->data(), free_when_done);
}

// A dataset as {column: array}: numeric columns as float64 (the CSV's %.17g text parsed back,
// so equal to the file's numbers bit for bit; empty cells NaN), text columns as str arrays.
py::dict dataset_to_dict(const io::Dataset& d);

// A JSON value as the equal Python object (json.loads of its text, so floats keep every bit).
py::object json_to_python(const nlohmann::json& j);

// A study's result: the object the CLI's --json prints (a JSON study) and, for a study that
// writes datasets, its tables ({column: array}) and sidecar. One Python class for all, named
// by `study`.
struct StudyResult {
  StudyResult(std::string study_, std::string headline_, py::object json_, py::object meta_ = py::none())
      : study(std::move(study_)), headline(std::move(headline_)), json(std::move(json_)), meta(std::move(meta_)) {}
  std::string study;     // the CLI command or figure stage, e.g. "basin-ball"
  std::string headline;  // the repr's numbers
  py::object json;       // dict: the --json object; None for a dataset-only study
  py::object meta;       // dict: the datasets' sidecar; None for a JSON-only study
  py::dict tables;       // name -> {column: array}, in the CLI's order of files
  py::dict extras;       // convenient attributes beyond the JSON (optimize: `reference`)
};

// A study's progress as the interpreter hears it: each unit finished on the calling thread checks
// for Ctrl-C, at most every 50 ms, and a KeyboardInterrupt stops the study.
study::Progress interrupt_progress();

// The model every kneed-biped function takes: params and reference (defaults Table I and the
// Section 5.2 reference), the --scuffing word and the --slope [rad], validated.
sim::WalkerInputs walker_inputs(const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r,
                                const std::string& scuffing, double slope);
// --dfc-gain / --dfc-state: none (or gain 0) is no control, as DfcOptions::control().
std::optional<analysis::dfc::Control> dfc_arg(const std::optional<double>& gain, const std::string& state);
unsigned threads_of(int threads);
// A swept grid as the sweep and orbit functions take it: start <= stop, step > 0, at least one
// foot radius; each failure a ValueError naming the argument.
struct SweptGrid {
  double from, to, step;
};
SweptGrid swept_grid(double start, double stop, double step, const std::vector<double>& radii);

// The Python enum classes, created at import (module.cpp); the casters below convert to them.
py::handle outcome_enum();
py::handle basin_class_enum();

// A walk or search that stopped with a typed outcome; raised in Python as kneewalk.WalkError.
struct WalkFailure : std::runtime_error {
  WalkFailure(const std::string& what, sim::Outcome o) : std::runtime_error(what), outcome(o) {}
  sim::Outcome outcome;
};

// The `scuffing` keyword, spelled as the CLI's --scuffing: 'ends-step' or 'ignored'.
inline sim::Scuffing scuffing_arg(const std::string& text) {
  const auto s = sim::scuffing_from_string(text);
  if (!s) throw std::invalid_argument("scuffing = '" + text + "': expected 'ends-step' or 'ignored'");
  return *s;
}

void bind_params(py::module_& m);
void bind_gait(py::module_& m);
void bind_studies(py::module_& m);
void bind_terrain(py::module_& m);
void bind_optimize(py::module_& m);
void bind_bifurcation(py::module_& m);
void bind_speed_radius(py::module_& m);
void bind_render(py::module_& m);
void bind_other_models(py::module_& m);

}  // namespace kneewalk::python

namespace pybind11::detail {

// sim::Outcome and analysis::BasinClass <-> members of the Python IntEnums of the same values.
#define KNEEWALK_INT_ENUM_CASTER(E, NAME, ENUM)                                                            \
  template <>                                                                                              \
  struct type_caster<E> {                                                                                  \
    PYBIND11_TYPE_CASTER(E, const_name(NAME));                                                             \
    bool load(handle src, bool) {                                                                          \
      if (!isinstance(src, ENUM())) return false;                                                          \
      value = static_cast<E>(src.attr("value").cast<int>());                                               \
      return true;                                                                                         \
    }                                                                                                      \
    static handle cast(E e, return_value_policy, handle) { return ENUM()(static_cast<int>(e)).release(); } \
  };
KNEEWALK_INT_ENUM_CASTER(kneewalk::sim::Outcome, "Outcome", kneewalk::python::outcome_enum)
KNEEWALK_INT_ENUM_CASTER(kneewalk::analysis::BasinClass, "BasinClass", kneewalk::python::basin_class_enum)
#undef KNEEWALK_INT_ENUM_CASTER

// params= and reference= arguments: None (the default), the parameter object, or a plain dict
// of its keyword arguments, validated by the class's own constructor (ValueError naming the
// parameter, TypeError for an unknown name).
template <class P>
struct params_arg_caster {
  PYBIND11_TYPE_CASTER(std::optional<P>, const_name("Optional[") + make_caster<P>::name + const_name(" | dict]"));
  bool load(handle src, bool convert) {
    if (src.is_none()) {
      value = std::nullopt;
      return true;
    }
    make_caster<P> inner;
    if (inner.load(src, convert)) {
      value = cast_op<const P&>(inner);
      return true;
    }
    if (!PyDict_Check(src.ptr())) return false;
    value = type::of<P>()(**reinterpret_borrow<dict>(src)).template cast<P>();
    return true;
  }
  static handle cast(const std::optional<P>& v, return_value_policy policy, handle parent) {
    if (!v) return none().release();
    return make_caster<P>::cast(*v, policy, parent);
  }
};
template <>
struct type_caster<std::optional<kneewalk::BipedParams>> : params_arg_caster<kneewalk::BipedParams> {};
template <>
struct type_caster<std::optional<kneewalk::ReferenceParams>> : params_arg_caster<kneewalk::ReferenceParams> {};
template <>
struct type_caster<std::optional<kneewalk::TelescopicParams>> : params_arg_caster<kneewalk::TelescopicParams> {};
template <>
struct type_caster<std::optional<kneewalk::TelescopicReference>> : params_arg_caster<kneewalk::TelescopicReference> {};

}  // namespace pybind11::detail
