#include "model_description.hpp"

#include <tinyxml2.h>

#include <cstdlib>
#include <stdexcept>

#include "fmu_archive.hpp"

namespace cosim::fmu {
namespace {

std::string required(const tinyxml2::XMLElement* e, const char* attribute,
                     const std::string& origin) {
  const char* v = e->Attribute(attribute);
  if (!v) throw std::runtime_error(origin + ": <" + e->Name() + "> has no attribute " + attribute);
  return v;
}

}  // namespace

const ScalarVariable* ModelDescription::find(const std::string& name) const {
  for (const auto& v : variables)
    if (v.name == name) return &v;
  return nullptr;
}

const ScalarVariable& ModelDescription::real(const std::string& name,
                                             const std::string& origin) const {
  const ScalarVariable* v = find(name);
  if (v && v->real) return *v;
  if (v) throw std::runtime_error(origin + ": variable '" + name + "' is not a Real");
  std::string some;
  for (std::size_t i = 0; i < variables.size() && i < 6; ++i)
    some += (i ? ", " : "") + variables[i].name;
  if (variables.size() > 6) some += ", ...";
  throw std::runtime_error(origin + " has no variable '" + name + "' (it has " +
                           (some.empty() ? "none" : some) + ")");
}

ModelDescription parse_model_description(const std::string& xml, const std::string& origin) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(origin + ": modelDescription.xml does not parse (" +
                             std::string(doc.ErrorStr()) + ")");
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "fmiModelDescription")
    throw std::runtime_error(origin + ": modelDescription.xml has no <fmiModelDescription>");
  const char* version = root->Attribute("fmiVersion");
  if (!version || std::string(version).rfind("2.", 0) != 0)
    throw std::runtime_error(origin + ": fmiVersion is '" + (version ? version : "") +
                             "', only FMI 2.0 is supported");
  ModelDescription md;
  md.model_name = required(root, "modelName", origin);
  md.guid = required(root, "guid", origin);
  const tinyxml2::XMLElement* cs = root->FirstChildElement("CoSimulation");
  if (!cs)
    throw std::runtime_error(origin +
                             " has no CoSimulation element (a model-exchange FMU; only "
                             "co-simulation FMUs can be participants)");
  md.model_identifier = required(cs, "modelIdentifier", origin);
  const tinyxml2::XMLElement* vars = root->FirstChildElement("ModelVariables");
  for (const tinyxml2::XMLElement* v = vars ? vars->FirstChildElement("ScalarVariable") : nullptr;
       v; v = v->NextSiblingElement("ScalarVariable")) {
    ScalarVariable sv;
    sv.name = required(v, "name", origin);
    const std::string vr = required(v, "valueReference", origin);
    char* end = nullptr;
    const unsigned long n = std::strtoul(vr.c_str(), &end, 10);
    if (vr.empty() || *end != '\0')
      throw std::runtime_error(origin + ": variable '" + sv.name + "' has valueReference '" + vr +
                               "', not a number");
    sv.value_reference = static_cast<unsigned>(n);
    const char* causality = v->Attribute("causality");
    sv.causality = causality ? causality : "local";
    sv.real = v->FirstChildElement("Real") != nullptr;
    md.variables.push_back(sv);
  }
  return md;
}

ModelDescription read_model_description(const std::string& fmu_path) {
  return parse_model_description(read_archive_entry(fmu_path, "modelDescription.xml"),
                                 "fmu file " + fmu_path);
}

}  // namespace cosim::fmu
