#include "cosim/core/fmu_settings.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "cosim/core/channel_settings.hpp"
#include "cosim/core/data_type_dispatch.hpp"
#include "cosim/core/record_fields.hpp"
#include "cosim/core/scenario.hpp"
#include "model_description.hpp"

namespace cosim {
namespace {

namespace fs = std::filesystem;

// <dir of this executable>/../fmu: build/bin/X and build/tests/X both find build/fmu/.
fs::path build_fmu_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path().parent_path() / "fmu";
}

std::vector<std::string> fields_of(TypeId t) {
  std::vector<std::string> names;
  with_data_type(t, [&](auto tag) { names = RecordFields<decltype(tag)>::names(); });
  return names;
}

// A key with a dot is one YAML key ("initial_state.theta_x"): Settings would read it as a path.
void flatten(const Settings& map, const std::string& prefix,
             std::vector<std::pair<std::string, double>>& out) {
  for (const auto& key : map.keys()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    const YAML::Node& node = map.node();
    const YAML::Node value = node[key];
    if (key.find('.') == std::string::npos && value.IsMap()) {
      flatten(map.child(key), name, out);
      continue;
    }
    out.emplace_back(name, map.number(key, value));
  }
}

}  // namespace

std::vector<std::pair<std::string, double>> fmu_parameters(const Settings& s) {
  std::vector<std::pair<std::string, double>> out;
  flatten(s.child("parameters"), "", out);
  return out;
}

std::string resolve_fmu_path(const Settings& s, const Scenario& sc) {
  const std::string given = s.get_string("fmu", "");
  if (given.empty()) s.fail("fmu", "missing: the FMU to run (fmu: PATH.fmu)");
  const std::string near_scenario = resolve_scenario_path(sc, given);
  if (fs::exists(near_scenario)) return near_scenario;
  if (!fs::path(given).is_absolute()) {
    const fs::path built = build_fmu_dir() / given;
    if (!built.empty() && fs::exists(built)) return built.lexically_normal().string();
  }
  s.fail("fmu", "file " + given + " does not exist (looked next to the scenario" +
                    (fs::path(given).is_absolute() ? "" : " and in <build>/fmu/") + ")");
  return {};
}

std::vector<OutputSpec> fmu_outputs(const Settings& s) {
  // The same rules as replay_source's `outputs:` (a data type per port).
  const ServiceSpec* replay = find_service("replay_source");
  return replay->outputs_from_settings(s);
}

std::vector<std::string> fmu_port_variables(const Settings& s, const std::string& port,
                                            const std::vector<std::string>& fields) {
  const Settings map = s.child("variables").child(port);
  for (const auto& key : map.keys())
    if (std::find(fields.begin(), fields.end(), key) == fields.end())
      map.fail(key, "is not a field of port '" + port + "'");
  std::vector<std::string> out;
  for (const auto& f : fields) out.push_back(map.get_string(f, f));
  return out;
}

void check_fmu_settings(const Settings& s, const Scenario& sc) {
  const std::string path = resolve_fmu_path(s, sc);
  // Named as the scenario names it: the resolved path may be <build>/fmu/'s, absolute.
  const std::string named = "fmu file " + s.get_string("fmu", "");
  fmu::ModelDescription md;
  try {
    md = fmu::read_model_description(path);
  } catch (const std::runtime_error& e) {
    s.fail("fmu", e.what());
  }
  const Settings variables = s.child("variables");
  std::vector<std::pair<std::string, TypeId>> ports;
  for (const auto& o : fmu_outputs(s)) ports.emplace_back(o.name, o.type);
  const ServiceSpec* self = find_service(s.get_string("service", "fmu"));
  const Settings inputs = s.child("inputs");
  if (self)
    for (const auto& i : self->inputs)
      if (inputs.has(i.name) || variables.has(i.name)) ports.emplace_back(i.name, i.type);
  for (const auto& key : variables.keys())
    if (std::none_of(ports.begin(), ports.end(), [&](const auto& p) { return p.first == key; }))
      variables.fail(key, "is not a port of this participant");
  for (const auto& [port, type] : ports) {
    const auto fields = fields_of(type);
    const auto vars = fmu_port_variables(s, port, fields);
    for (std::size_t i = 0; i < vars.size(); ++i) {
      try {
        md.real(vars[i], named);
      } catch (const std::runtime_error& e) {
        const std::string why =
            std::string(e.what()) + " for field " + fields[i] + " of port '" + port + "'";
        if (variables.child(port).has(fields[i])) variables.child(port).fail(fields[i], why);
        s.fail("fmu", why);
      }
    }
  }
  for (const auto& [name, value] : fmu_parameters(s)) {
    try {
      md.real(name, named);
    } catch (const std::runtime_error& e) {
      s.fail("parameters", e.what());
    }
  }
}

}  // namespace cosim
