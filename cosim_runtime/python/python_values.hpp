#pragma once
// The data types as Python classes (cosim.CmgMeasurement, cosim.CmgCommand, ...): the fields by
// name in CSV order (RecordFields), a constructor taking them by keyword, array() for numpy.
// Generic over every data type (with_data_type), so a new wire type needs nothing here.
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/core/record_fields.hpp"

namespace cosim::python {

namespace py = pybind11;

void bind_values(py::module_& m);

// A value of type T from what a script publishes: an instance of T's class, a mapping with
// every field, or a sequence of numbers in field order (a list, a numpy array). Throws
// std::invalid_argument (Python's ValueError) starting with `what` ("output 'command'").
template <class T>
T value_from(py::handle obj, const std::string& what) {
  if (py::isinstance<T>(obj)) return obj.cast<T>();
  const std::vector<std::string> names = RecordFields<T>::names();
  std::vector<double> values(names.size(), 0.0);
  if (py::isinstance<py::dict>(obj)) {
    const auto d = py::reinterpret_borrow<py::dict>(obj);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (!d.contains(names[i]))
        throw std::invalid_argument(what + ": the mapping has no field '" + names[i] + "'");
      values[i] = d[names[i].c_str()].cast<double>();
    }
    if (d.size() != names.size())
      throw std::invalid_argument(what + ": the mapping has fields besides " +
                                  std::to_string(names.size()) + " of its type");
    return RecordFields<T>::from_values(values);
  }
  if (!py::isinstance<py::sequence>(obj) && !py::hasattr(obj, "__len__"))
    throw std::invalid_argument(what + ": expected a value, a mapping or " +
                                std::to_string(names.size()) + " numbers, got " +
                                std::string(py::str(py::type::of(obj))));
  if (py::len(obj) != names.size())
    throw std::invalid_argument(what + ": expected " + std::to_string(names.size()) +
                                " numbers, got " + std::to_string(py::len(obj)));
  for (std::size_t i = 0; i < names.size(); ++i) values[i] = obj[py::int_(i)].cast<double>();
  return RecordFields<T>::from_values(values);
}

}  // namespace cosim::python
