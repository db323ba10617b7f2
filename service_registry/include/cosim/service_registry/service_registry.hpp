#pragma once
// Every service linked into this program, for running participants as threads of it
// (`cosim run --inproc`). The catalog (service_catalog.hpp) says what a service is; this says
// how to set one up without starting its executable.
#include <string>
#include <vector>

#include "cosim/core/service_entry.hpp"

namespace cosim {

const std::vector<const ServiceEntry*>& linked_services();
const ServiceEntry* find_linked_service(const std::string& name);  // nullptr if not linked

}  // namespace cosim
