#pragma once
// The settings of `service: fmu` (docs/fmu.md), read alike by the catalog's check (so that
// `cosim validate` refuses what the participant would) and by the participant itself.
//   fmu: PATH.fmu                      relative to the scenario file's directory; if no file is
//                                      there, to <build>/fmu/ (the executables' ../fmu)
//   outputs: {PORT: TYPE}              the output ports and their data types
//   variables: {PORT: {FIELD: VAR}}    FMU variable of each field (default: the field's name)
//   parameters: {VAR: number}          fmi2SetReal before initialization; nested mappings
//                                      name structured variables: {a: {b: 1}} sets a.b
#include <string>
#include <utility>
#include <vector>

#include "cosim/core/service_catalog.hpp"
#include "cosim/core/settings.hpp"

namespace cosim {

struct Scenario;

// The .fmu the settings name, resolved; fails on `fmu` when it is missing or no file exists.
std::string resolve_fmu_path(const Settings& s, const Scenario& sc);
// `outputs: {PORT: TYPE}`, as replay_source's; fails on `outputs`.
std::vector<OutputSpec> fmu_outputs(const Settings& s);
// The FMU variable of each of `fields` of `port`; fails on `variables` for a field that the
// port's type does not have.
std::vector<std::string> fmu_port_variables(const Settings& s, const std::string& port,
                                            const std::vector<std::string>& fields);
// `parameters:` flattened to (FMU variable, value): nested keys joined with '.', so both
// {initial_state.theta_x: 1e-4} and {initial_state: {theta_x: 1e-4}} (what --set
// plant.parameters.initial_state.theta_x=1e-4 makes) name initial_state.theta_x. Fails on a
// value that is not a number.
std::vector<std::pair<std::string, double>> fmu_parameters(const Settings& s);
// The FMU opens as a zip, its modelDescription.xml parses with a CoSimulation element, and every
// mapped port field and parameter is one of its Real variables. Fails on `fmu`, `variables` or
// `parameters`.
void check_fmu_settings(const Settings& s, const Scenario& sc);

}  // namespace cosim
