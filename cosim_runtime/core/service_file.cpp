#include "cosim/core/service_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "cosim/core/scenario.hpp"
#include "cosim/core/settings_keys.hpp"

namespace fs = std::filesystem;

namespace cosim {
namespace {

const std::map<std::string, SettingKind> kKinds = {
    {"number", SettingKind::number},     {"integer", SettingKind::integer},
    {"boolean", SettingKind::boolean},   {"string", SettingKind::string},
    {"duration", SettingKind::duration}, {"mapping", SettingKind::mapping},
    {"list", SettingKind::list}};

TypeId data_type_of(const Settings& s, const std::string& key, const std::string& name) {
  const auto t = data_type_named(name);
  if (!t) s.fail(key, "unknown data type '" + name + "'");
  return *t;
}

}  // namespace

ServiceSpec parse_service_file(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(SourceLocation{origin, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  if (!root.IsMap())
    throw ScenarioError(SourceLocation{origin, 1, 1}, "a service file is a mapping");
  const Settings s(root, origin, "service file");
  only_keys(s, "a service file",
            {"name", "executable", "description", "inputs", "outputs", "settings", "has_update"});
  ServiceSpec spec;
  spec.name = s.get_string("name", "");
  if (spec.name.empty()) s.fail("name", "missing: the service's name (what scenarios say)");
  spec.executable = s.get_string("executable", spec.name);
  spec.description = s.get_string("description", "");
  spec.has_update = s.get_bool("has_update", false);
  std::vector<std::string> feedthrough;
  const Settings inputs = s.child("inputs");
  for (const auto& port : inputs.keys()) {
    InputSpec in{port, TypeId::cmg_state, true};
    bool through = true;
    if (inputs.node()[port].IsMap()) {
      const Settings i = inputs.child(port);
      only_keys(i, "an input", {"type", "feedthrough", "required"});
      in.type = data_type_of(i, "type", i.get_string("type", ""));
      in.required = i.get_bool("required", true);
      through = i.get_bool("feedthrough", true);
    } else {
      in.type = data_type_of(inputs, port, inputs.get_string(port, ""));
    }
    spec.inputs.push_back(in);
    if (through) feedthrough.push_back(port);
  }
  spec.feedthrough = [feedthrough](const Settings&, const std::string& input) {
    return std::find(feedthrough.begin(), feedthrough.end(), input) != feedthrough.end();
  };
  const Settings outputs = s.child("outputs");
  for (const auto& port : outputs.keys())
    spec.outputs.push_back({port, data_type_of(outputs, port, outputs.get_string(port, ""))});
  const Settings settings = s.child("settings");
  for (const auto& key : settings.keys()) {
    const Settings k = settings.child(key);
    only_keys(k, "a setting", {"kind", "help"});
    const std::string kind = k.get_string("kind", "string");
    const auto it = kKinds.find(kind);
    if (it == kKinds.end())
      k.fail("kind", "unknown kind '" + kind +
                         "' (known: number, integer, boolean, string, duration, mapping, list)");
    spec.settings.push_back({key, it->second, k.get_string("help", "")});
  }
  return spec;
}

std::vector<std::string> service_file_dirs() {
  std::vector<std::string> dirs;
  if (const char* path = std::getenv("COSIM_SERVICE_PATH")) {
    std::string p = path;
    for (std::size_t at = 0; at <= p.size();) {
      const auto colon = std::min(p.find(':', at), p.size());
      if (colon > at) dirs.push_back(p.substr(at, colon - at));
      at = colon + 1;
    }
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path().parent_path() / "services").string());
  return dirs;
}

std::vector<ServiceFile> load_service_files() {
  std::vector<ServiceFile> out;
  for (const auto& dir : service_file_dirs()) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string n = e.path().filename().string();
      if (n.size() > 13 && n.ends_with(".service.yaml")) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files)
      out.push_back({f.string(), parse_service_file(read_scenario_file(f), f.string())});
  }
  return out;
}

}  // namespace cosim
