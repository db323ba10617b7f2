#include "cosim/orchestrator/participant_command.hpp"

#include <cstdlib>
#include <filesystem>

#include "cosim/core/python_service_spec.hpp"
#include "cosim/core/service_catalog.hpp"

namespace cosim {

std::string ParticipantCommand::shell_line() const {
  if (in_bin) return std::filesystem::path(program).filename().string();
  std::string line;
  for (const auto& v : environment) line += v + " ";
  line += program;
  for (const auto& a : args) line += " " + a;
  return line;
}

ParticipantCommand participant_command(const ParticipantSpec& p, const Scenario& sc,
                                       const std::string& bin_dir) {
  const ServiceSpec* svc = find_service(p.service);
  // A service file may name its executable by an absolute path (service_file.hpp).
  if (p.service != "python")
    return {svc->executable.starts_with("/") ? svc->executable : bin_dir + "/" + svc->executable,
            {},
            {},
            true};
  // The module sits beside bin/ in the build tree (cosim_runtime/python/CMakeLists.txt); an
  // inherited PYTHONPATH stays behind it (the script may import the user's own modules).
  const std::string module_dir =
      std::filesystem::weakly_canonical(std::filesystem::path(bin_dir) / ".." / "python").string();
  const char* inherited = std::getenv("PYTHONPATH");
  std::string path = module_dir;
  if (inherited && *inherited) path += std::string(":") + inherited;
  const std::string script =
      std::filesystem::absolute(python_script_path(p.settings, sc)).lexically_normal().string();
  return {COSIM_PYTHON_EXECUTABLE, {script}, {"PYTHONPATH=" + path}, false};
}

}  // namespace cosim
