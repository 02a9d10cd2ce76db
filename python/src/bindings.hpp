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

#include "analysis/basin.hpp"
#include "study/basin.hpp"
#include "io/dataset.hpp"
#include "sim/hybrid.hpp"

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
void bind_other_models(py::module_& m);

}  // namespace kneewalk::python

namespace pybind11::detail {

// sim::Outcome and analysis::BasinClass <-> members of the Python IntEnums of the same values.
#define KNEEWALK_INT_ENUM_CASTER(E, NAME, ENUM)                                             \
  template <>                                                                               \
  struct type_caster<E> {                                                                   \
    PYBIND11_TYPE_CASTER(E, const_name(NAME));                                              \
    bool load(handle src, bool) {                                                           \
      if (!isinstance(src, ENUM())) return false;                                           \
      value = static_cast<E>(src.attr("value").cast<int>());                                \
      return true;                                                                          \
    }                                                                                       \
    static handle cast(E e, return_value_policy, handle) {                                  \
      return ENUM()(static_cast<int>(e)).release();                                         \
    }                                                                                       \
  };
KNEEWALK_INT_ENUM_CASTER(kneewalk::sim::Outcome, "Outcome", kneewalk::python::outcome_enum)
KNEEWALK_INT_ENUM_CASTER(kneewalk::analysis::BasinClass, "BasinClass", kneewalk::python::basin_class_enum)
#undef KNEEWALK_INT_ENUM_CASTER

}  // namespace pybind11::detail
