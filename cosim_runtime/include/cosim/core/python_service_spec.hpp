#pragma once
// The `python` service: a participant written in Python with the `cosim` module
// (cosim_runtime/python, docs/python.md). Its ports come from the scenario, not from a fixed
// list: `outputs: {PORT: TYPE}`, and one input per entry of its `inputs:` wiring, of the wired
// output's type. Every input is direct feedthrough (a controller) unless `feedthrough:` says
// otherwise (false, or the list of the inputs that are).
#include <string>

#include "cosim/core/service_catalog.hpp"

namespace cosim {

ServiceSpec python_service_spec();

// The script a python participant runs: `script:` itself when absolute, else relative to the
// directory of the scenario file (so a shipped scenario works from any working directory).
std::string python_script_path(const Settings& settings, const Scenario& scenario);

}  // namespace cosim
