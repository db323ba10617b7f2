#include "python_values.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "cosim/core/data_type_dispatch.hpp"
#include "cosim/core/service_catalog.hpp"

namespace cosim::python {
namespace {

template <class T>
void bind_value(py::module_& m, const char* name) {
  using F = RecordFields<T>;
  py::class_<T> cls(m, name);
  const std::string type = name;
  cls.def(py::init([type](const py::kwargs& kw) {
            const std::vector<std::string> names = F::names();
            std::vector<double> v(names.size(), 0.0);
            std::size_t used = 0;
            for (std::size_t i = 0; i < names.size(); ++i)
              if (kw.contains(names[i])) {
                v[i] = kw[names[i].c_str()].template cast<double>();
                ++used;
              }
            if (used != kw.size())
              throw py::type_error(type + ": unknown field among " + std::string(py::repr(kw)) +
                                   " (fields: " + std::string(py::str(py::cast(names))) + ")");
            return F::from_values(v);
          }),
          "Fields by keyword; the ones not given are 0.");
  const std::vector<std::string> names = F::names();
  for (std::size_t i = 0; i < names.size(); ++i)
    cls.def_property(
        names[i].c_str(), [i](const T& v) { return F::values(v)[i]; },
        [i](T& v, double x) {
          std::vector<double> values = F::values(v);
          values[i] = x;
          v = F::from_values(values);
        });
  cls.attr("fields") = py::tuple(py::cast(names));
  cls.def(
      "array",
      [](const T& v) {
        const std::vector<double> values = F::values(v);
        return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
      },
      "The fields as a numpy array, in `fields` order.");
  cls.def_static(
      "of", [type](const py::object& v) { return value_from<T>(v, type + ".of()"); },
      "What Output.publish makes of a value: an instance, a mapping of every field, or the "
      "numbers in field order.");
  cls.def("to_list", [](const T& v) { return F::values(v); });
  cls.def("to_dict", [](const T& v) {
    py::dict d;
    const std::vector<double> values = F::values(v);
    const std::vector<std::string> n = F::names();
    for (std::size_t i = 0; i < n.size(); ++i) d[n[i].c_str()] = values[i];
    return d;
  });
  cls.def("__eq__", [](const T& a, const T& b) { return F::values(a) == F::values(b); });
  cls.def("__repr__", [type](const T& v) {
    std::string out = type + "(";
    const std::vector<double> values = F::values(v);
    const std::vector<std::string> n = F::names();
    for (std::size_t i = 0; i < n.size(); ++i)
      out += (i ? ", " : "") + n[i] + "=" + std::string(py::repr(py::float_(values[i])));
    return out + ")";
  });
}

}  // namespace

void bind_values(py::module_& m) {
  for (const TypeId t : data_types())
    with_data_type(t, [&](auto v) { bind_value<decltype(v)>(m, type_name(t)); });
}

}  // namespace cosim::python
