#pragma once
// What the loader needs from an FMU's modelDescription.xml (FMI 2.0 section 2.2): the
// co-simulation model identifier (the shared library's name), the guid fmi2Instantiate checks,
// and the scalar variables by name. Only Real variables can be mapped to ports and parameters.
#include <string>
#include <vector>

namespace cosim::fmu {

struct ScalarVariable {
  std::string name;
  unsigned value_reference = 0;
  std::string causality;  // parameter, input, output, local, ... (default local)
  bool real = false;      // a <Real> child: the only type the loader reads and writes
};

struct ModelDescription {
  std::string model_name;
  std::string guid;
  std::string model_identifier;  // of <CoSimulation>
  std::vector<ScalarVariable> variables;

  // The variable called `name`, or nullptr.
  const ScalarVariable* find(const std::string& name) const;
  // The Real variable called `name`; throws std::runtime_error "<origin> has no Real variable
  // 'name'" naming a few that it has.
  const ScalarVariable& real(const std::string& name, const std::string& origin) const;
};

// Throws std::runtime_error naming `origin` when the XML does not parse, the root is not
// fmiModelDescription, there is no CoSimulation element (a model-exchange-only FMU) or a
// required attribute is missing.
ModelDescription parse_model_description(const std::string& xml, const std::string& origin);
// The modelDescription.xml of the .fmu at `fmu_path`, read without unpacking.
ModelDescription read_model_description(const std::string& fmu_path);

}  // namespace cosim::fmu
