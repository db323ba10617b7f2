#pragma once
// The `cosim` module's participant: a script's view of one ParticipantRuntime. cosim.main()
// runs the same command line, connection and exit codes as every C++ service (service_main),
// with the script's configure(p) as the service's set-up: it declares ports and callbacks on p.
#include <pybind11/pybind11.h>

namespace cosim::python {

namespace py = pybind11;

void bind_participant(py::module_& m);

}  // namespace cosim::python
