#include "cosim/core/python_service_spec.hpp"

#include <filesystem>

#include "cosim/core/scenario.hpp"
#include "cosim/core/step_graph.hpp"

namespace cosim {
namespace {

namespace fs = std::filesystem;

// A python participant's ports carry one sample per step: the module has no event ports.
void require_periodic(const Settings& s, const std::string& key, TypeId t) {
  if (is_event_type(t))
    s.fail(key, "is of event type " + std::string(type_name(t)) +
                    "; a python participant's ports are periodic (one sample per step)");
}

std::vector<OutputSpec> python_outputs(const Settings& s) {
  std::vector<OutputSpec> out;
  if (!s.has("outputs")) return out;
  const Settings outs = s.child("outputs");
  if (!outs.node().IsMap())
    s.fail("outputs", "must map each output port to its data type, e.g. {command: CmgCommand}");
  for (const auto& port : outs.keys()) {
    const std::string type = outs.get_string(port, "");
    const auto t = data_type_named(type);
    if (!t) outs.fail(port, "unknown data type '" + type + "' (known: " + known_data_types() + ")");
    require_periodic(outs, port, *t);
    out.push_back({port, *t});
  }
  return out;
}

// One input per wire, of the type of the output it reads (StepGraph::build then finds them
// consistent by construction); an unknown source or port is named here.
std::vector<InputSpec> python_inputs(const ParticipantSpec& p, const Scenario& sc) {
  std::vector<InputSpec> in;
  for (const auto& w : p.inputs) {
    const std::optional<OutputSpec> o = find_output(sc, w.source, w.port);
    if (!o)
      throw ScenarioError(w.where, "participant '" + p.name + "': input '" + w.input + "' reads '" +
                                       w.signal() + "', which is no participant's output");
    require_periodic(p.settings.child("inputs"), w.input, o->type);
    in.push_back({w.input, o->type, true});
  }
  return in;
}

// `feedthrough:` is true, false, or a list (Settings::child would take only a mapping).
bool feedthrough_is_flag(const Settings& s) { return s.node()["feedthrough"].IsScalar(); }

bool python_feedthrough(const Settings& s, const std::string& input) {
  if (!s.has("feedthrough")) return true;
  if (feedthrough_is_flag(s)) return s.get_bool("feedthrough", true);
  for (const auto& name : s.get_string_list("feedthrough"))
    if (name == input) return true;
  return false;
}

void check_python(const Settings& s, const Scenario& sc) {
  if (s.get_string("script", "").empty())
    s.fail("script", "missing: the Python script this participant runs (script: PATH.py)");
  const std::string script = python_script_path(s, sc);
  std::error_code ec;
  if (!fs::is_regular_file(script, ec))
    s.fail("script", "cannot read '" + script +
                         "' (a relative path is relative to the scenario file's directory)");
  python_outputs(s);
  s.child("settings");  // fails naming the key unless a mapping
  if (s.has("feedthrough") && !feedthrough_is_flag(s)) {
    const Settings wired = s.child("inputs");
    for (const auto& name : s.get_string_list("feedthrough"))
      if (!wired.has(name))
        s.fail("feedthrough", "names '" + name + "', which is not one of its inputs");
  } else if (s.has("feedthrough")) {
    s.get_bool("feedthrough", true);  // fails naming the key unless true or false
  }
}

}  // namespace

std::string python_script_path(const Settings& settings, const Scenario& scenario) {
  const fs::path script = settings.get_string("script", "");
  if (script.is_absolute() || script.empty()) return script.string();
  return (fs::path(scenario.origin).parent_path() / script).lexically_normal().string();
}

ServiceSpec python_service_spec() {
  ServiceSpec s;
  s.name = "python";
  s.executable = "python3";  // the launcher runs the module's interpreter with the script
  s.description =
      "a participant written in Python with the cosim module (docs/python.md); ports from "
      "`outputs:` and the `inputs:` wiring";
  s.settings = {
      {"script", SettingKind::string,
       "the Python script (relative: to the scenario file's directory)"},
      {"outputs", SettingKind::mapping, "PORT: TYPE for each output, e.g. {command: CmgCommand}"},
      {"feedthrough", SettingKind::list,
       "true (default: every input is needed for the outputs of the step) | false | [INPUT, ...]"},
      {"settings", SettingKind::mapping,
       "the script's own settings (p.settings), e.g. {alpha: 0.1}"}};
  s.feedthrough = python_feedthrough;
  // The script may set an update callback: its done is its own (never implied by a consumer's).
  s.has_update = true;
  s.check_settings = check_python;
  s.outputs_from_settings = python_outputs;
  s.inputs_from_wiring = python_inputs;
  return s;
}

}  // namespace cosim
