// The `cosim` Python module: participants written in Python over the C++ participant runtime
// (the same protocol, roster, swaps and failover as a C++ service). See docs/python.md.
#include <pybind11/pybind11.h>

#include "cosim/core/service_catalog.hpp"
#include "python_participant.hpp"
#include "python_values.hpp"

PYBIND11_MODULE(cosim, m) {
  m.doc() = "cosim participants in Python (docs/python.md)";
  cosim::python::bind_values(m);
  cosim::python::bind_participant(m);
  m.def("data_types", [] {
    pybind11::list l;
    for (const cosim::TypeId t : cosim::data_types()) l.append(cosim::type_name(t));
    return l;
  });
}
