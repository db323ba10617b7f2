// Writes the CMG plant FMU's modelDescription.xml (FMI 2.0 section 2.2) from the variable table
// the FMU itself is compiled from (cmg_plant_fmu_variables.hpp). Usage: PROGRAM OUTPUT.xml
#include <cstdio>
#include <fstream>
#include <string>

#include "cmg_plant_fmu_variables.hpp"

int main(int argc, char** argv) {
  using namespace cosim::cmg_fmu;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT.xml\n", argv[0]);
    return 2;
  }
  std::ofstream out(argv[1]);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"cmg_plant\" guid=\"" << kGuid
      << "\"\n    description=\"NASA CR-66904 CMG + platform (the project's cmg_plant model, "
         "CVODE)\"\n    generationTool=\"cosim\" variableNamingConvention=\"flat\" "
         "numberOfEventIndicators=\"0\">\n"
      << "  <CoSimulation modelIdentifier=\"" << kModelIdentifier
      << "\" canHandleVariableCommunicationStepSize=\"true\" canNotUseMemoryManagementFunctions="
         "\"true\"/>\n"
      << "  <ModelVariables>\n";
  char start[64];
  for (unsigned i = 0; i < kVariableCount; ++i) {
    const Variable& v = kVariables[i];
    out << "    <ScalarVariable name=\"" << v.name << "\" valueReference=\"" << i << "\"";
    if (!v.description.empty()) out << " description=\"" << v.description << "\"";
    switch (v.causality) {
      case Causality::output:
        out << " causality=\"output\" variability=\"continuous\" initial=\"calculated\">\n"
            << "      <Real/>\n";
        break;
      case Causality::input:
      case Causality::parameter:
        std::snprintf(start, sizeof start, "%.17g", v.start);
        out << (v.causality == Causality::input ? " causality=\"input\" variability=\"continuous\""
                                                : " causality=\"parameter\" variability=\"fixed\"")
            << ">\n      <Real start=\"" << start << "\"/>\n";
        break;
    }
    out << "    </ScalarVariable>\n";
  }
  out << "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n";
  for (unsigned i = 0; i < kVariableCount; ++i)
    if (kVariables[i].causality == Causality::output)
      out << "      <Unknown index=\"" << i + 1 << "\" dependencies=\"\"/>\n";
  out << "    </Outputs>\n    <InitialUnknowns>\n";
  for (unsigned i = 0; i < kVariableCount; ++i)
    if (kVariables[i].causality == Causality::output)
      out << "      <Unknown index=\"" << i + 1 << "\"/>\n";
  out << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
  return out ? 0 : 1;
}
