// Parameter objects from the field tables (model/fields.hpp): each parameter is named, described
// and range-checked there once; here they become keyword arguments and read-only attributes.
// Objects are immutable and always valid: replace(**kw) returns a validated copy. The members
// outside the tables (ReferenceParams::shape and table) and l's derivation are handled here by type.
#include <span>
#include <sstream>
#include <type_traits>

#include "bindings.hpp"
#include "model/fields.hpp"
#include "model/knee_table.hpp"
#include "model/params.hpp"
#include "model/telescopic_biped.hpp"

namespace kneewalk::python {

namespace {

// The members outside the field tables, by type: ReferenceParams' Bezier ordinates `shape`.
template <class P>
bool assign_extra(P&, const std::string&, const py::handle&) {
  return false;
}
// table: (t, angle), two sequences of equal length, or an (n, 2) array of rows; None removes it.
std::shared_ptr<const KneeTable> table_of(const py::handle& value) {
  if (value.is_none()) return nullptr;
  const char* what =
      "ReferenceParams: parameter table must be (t, angle), two sequences of numbers, or an (n, 2) array";
  std::vector<double> t, f;
  try {
    const py::array_t<double, py::array::forcecast> a = py::array_t<double, py::array::forcecast>::ensure(value);
    if (!a) throw py::type_error(what);
    if (a.ndim() == 2 && a.shape(1) == 2 && a.shape(0) != 2) {
      for (py::ssize_t i = 0; i < a.shape(0); ++i) {
        t.push_back(a.at(i, 0));
        f.push_back(a.at(i, 1));
      }
    } else if (a.ndim() == 2 && a.shape(0) == 2) {
      for (py::ssize_t i = 0; i < a.shape(1); ++i) {
        t.push_back(a.at(0, i));
        f.push_back(a.at(1, i));
      }
    } else {
      throw py::type_error(what);
    }
  } catch (const py::error_already_set&) {
    throw py::type_error(what);
  }
  return std::make_shared<const KneeTable>(std::move(t), std::move(f));  // ParameterError: ValueError
}

bool assign_extra(ReferenceParams& r, const std::string& name, const py::handle& value) {
  if (name == "table") {
    r.table = table_of(value);
    return true;
  }
  if (name != "shape") return false;
  if (py::isinstance<py::str>(value) || !py::isinstance<py::sequence>(value))
    throw py::type_error("ReferenceParams: parameter shape must be a sequence of numbers (the Bezier ordinates [rad])");
  r.shape.clear();
  for (const py::handle c : value.cast<py::sequence>()) {
    if (py::isinstance<py::bool_>(c) || !PyNumber_Check(c.ptr()))
      throw py::type_error("ReferenceParams: parameter shape must hold numbers, not " +
                           std::string(py::str(py::type::handle_of(c).attr("__name__"))));
    r.shape.push_back(c.cast<double>());
  }
  return true;
}

// l is a2 + a3 by definition: naming a segment without l keeps the leg whole, so that
// BipedParams(a2=0.5) is the leg of thigh 0.5 m rather than an error.
void derive(BipedParams& p, const py::dict& kw) {
  if (!kw.contains("l") && (kw.contains("a2") || kw.contains("a3"))) p.l = p.a2 + p.a3;
}
// An own flexion starts at t = 0 (δ = 0) and a table fixes T_set to its period, unless named.
void derive(ReferenceParams& r, const py::dict& kw) {
  const bool own = (kw.contains("shape") && !r.shape.empty()) || (kw.contains("table") && r.table);
  if (own && !kw.contains("delta")) r.delta = 0.0;
  if (kw.contains("table") && r.table && !kw.contains("Tset")) r.Tset = r.table->period();
}
template <class P>
void derive(P&, const py::dict&) {}

template <class P>
void assign(P& p, const py::dict& kw, std::span<const Field<P>> fields, const char* cls) {
  for (const auto& [key, value] : kw) {
    const std::string name = py::str(key);
    if (assign_extra(p, name, value)) continue;
    const Field<P>* f = nullptr;
    for (const auto& candidate : fields)
      if (name == candidate.name) f = &candidate;
    if (!f) throw py::type_error(std::string(cls) + "() got an unexpected keyword argument '" + name + "'");
    if (py::isinstance<py::bool_>(value) || !PyNumber_Check(value.ptr()))
      throw py::type_error(std::string(cls) + ": parameter " + name + " must be a number, not " +
                           std::string(py::str(py::type::handle_of(value).attr("__name__"))));
    p.*(f->member) = value.template cast<double>();
  }
  derive(p, kw);
  p.validate();  // ParameterError is a std::invalid_argument: ValueError naming the parameter
}

// {name: value} of the field table, and the extra members.
template <class P>
py::dict to_dict(const P& p, std::span<const Field<P>> fields) {
  py::dict d;
  for (const auto& f : fields) d[f.name] = p.*f.member;
  if constexpr (std::is_same_v<P, ReferenceParams>) {
    if (!p.shape.empty()) d["shape"] = py::cast(p.shape);  // a Bezier flexion; eq. (4) has none
    if (p.table) d["table"] = py::make_tuple(py::cast(p.table->times()), py::cast(p.table->angles()));
  }
  return d;
}

template <class P>
std::string field_list(std::span<const Field<P>> fields) {
  std::ostringstream s;
  const P defaults;
  for (const auto& f : fields) {
    s << "    " << f.name << " = " << format_number(defaults.*f.member) << ": " << f.help << "; " << f.range.describe()
      << "\n";
  }
  return s.str();
}

template <class P>
py::class_<P> bind_fields(py::module_& m, const char* cls, const std::string& what, std::span<const Field<P>> fields,
                          const std::string& more = "") {
  const std::string doc = what + "\n\nKeyword construction; unnamed parameters keep their defaults:\n" +
                          field_list(fields) + more +
                          "\nInvalid values raise ValueError naming the parameter. Immutable: use replace().";
  py::class_<P> c(m, cls, doc.c_str());
  c.def(py::init([fields, cls](const py::kwargs& kw) {
          P p;
          assign(p, kw, fields, cls);
          return p;
        }),
        "Keyword arguments only, each a parameter listed in the class documentation.");
  for (const auto& f : fields) {
    const std::string help = std::string(f.help) + "; " + f.range.describe();
    c.def_property_readonly(
        f.name, [member = f.member](const P& p) { return p.*member; }, help.c_str());
  }
  c.def(
      "replace",
      [fields, cls](const P& self, const py::kwargs& kw) {
        P p = self;
        assign(p, kw, fields, cls);
        return p;
      },
      "A copy with the named parameters changed (validated).");
  c.def(
      "to_dict", [fields](const P& p) { return to_dict(p, fields); },
      std::is_same_v<P, ReferenceParams>
          ? "{name: value} of every parameter, in the field table's order; 'shape' and 'table' ((t, angle)) too when set."
          : "{name: value} of every parameter, in the field table's order.");
  c.def("__repr__", [fields, cls](const P& p) {
    std::string s = std::string(cls) + "(";
    for (const auto& f : fields)
      s += std::string(&f == fields.data() ? "" : ", ") + f.name + "=" + std::string(py::repr(py::float_(p.*f.member)));
    if constexpr (std::is_same_v<P, ReferenceParams>) {
      if (!p.shape.empty()) s += ", shape=" + std::string(py::repr(py::cast(p.shape)));
      if (p.table) s += ", table=<" + std::to_string(p.table->times().size()) + " samples>";
    }
    return s + ")";
  });
  auto values = [fields](const P& p) {
    py::list v;
    for (const auto& f : fields) v.append(p.*f.member);
    if constexpr (std::is_same_v<P, ReferenceParams>) {
      v.append(py::tuple(py::cast(p.shape)));
      v.append(p.table ? py::make_tuple(py::tuple(py::cast(p.table->times())), py::tuple(py::cast(p.table->angles())))
                       : py::tuple());
    }
    return py::tuple(v);
  };
  c.def(
      "__eq__", [values](const P& a, const P& b) { return values(a).equal(values(b)); }, py::is_operator());
  c.def("__hash__", [values](const P& p) { return py::hash(values(p)); });
  c.def(py::pickle([fields](const P& p) { return to_dict(p, fields); },
                   [fields, cls](const py::dict& d) {
                     P p;
                     assign(p, d, fields, cls);
                     return p;
                   }));
  return c;
}

}  // namespace

void bind_params(py::module_& m) {
  bind_fields<BipedParams>(m, "BipedParams",
                           "Physical parameters of the kneed biped (Table I). The stance leg is one rigid body whose\n"
                           "m1, r1, I are derived from the swing leg's segments.",
                           biped_fields(), "\nl defaults to a2 + a3 when a segment is named without it.")
      .def_property_readonly("m1", &BipedParams::m1, "stance leg mass m2 + m3 [kg] (derived)")
      .def_property_readonly("r1", &BipedParams::r1, "stance leg centre of mass from the sole end [m] (derived)")
      .def_property_readonly("I", &BipedParams::I, "stance leg inertia about its centre of mass [kg m^2] (derived)")
      .def_property_readonly("total_mass", &BipedParams::total_mass, "M_g = 2 m1 + mH of eq. (14) [kg]")
      .def(
          "with_thigh_length",
          [](const BipedParams& p, double a2) {
            BipedParams q = with_thigh_length(p, a2);
            q.validate();
            return q;
          },
          py::arg("a2"), "The Section 6.1 family: thigh length a2 with a2 + a3 = l, r2 = a2/2, r3 = a3/2.");
  bind_fields<ReferenceParams>(
      m, "ReferenceParams", "The knee flexion reference of eq. (4): bending from delta to Tset, amplitude Am.",
      reference_fields(),
      "    shape = []: Bezier ordinates [rad] of the flexion on [0, Tset] instead of eq. (4)\n"
      "      (Am unused, delta 0 unless given); at most 12, each in [-pi, pi]\n"
      "    table = None: an own sampled flexion, (t, angle) or an (n, 2) array [s, rad], through a\n"
      "      periodic cubic spline: t from 0 to Tset (Tset its last time unless given), angle 0 at\n"
      "      both ends; Am unused, delta 0 unless given. A bad sample raises ValueError naming it\n")
      .def_property_readonly(
          "shape", [](const ReferenceParams& r) { return r.shape; },
          "Bezier ordinates of the flexion [rad]; empty: eq. (4)")
      .def_property_readonly(
          "table",
          [](const ReferenceParams& r) -> py::object {
            if (!r.table) return py::none();
            std::vector<double> t = r.table->times(), f = r.table->angles();
            return py::make_tuple(to_numpy(std::move(t)), to_numpy(std::move(f)));
          },
          "the sampled flexion (t, angle) as NumPy arrays; None: eq. (4) or a Bezier flexion");
  bind_fields<TelescopicParams>(
      m, "TelescopicParams",
      "The telescopic-leg biped of Fig. 3 (point masses, point feet). The paper does not print\n"
      "its parameters: paper/telescopic.toml holds the assumed ones (see telescopic_spec()).",
      telescopic_fields());
  bind_fields<TelescopicReference>(m, "TelescopicReference", "The swing-leg mass reference of eq. (2).",
                                   telescopic_reference_fields());
}

}  // namespace kneewalk::python
