#include "cosim/orchestrator/run_placement.hpp"

#include <cstdlib>
#include <stdexcept>

namespace cosim {

RunPlacement::RunPlacement(const Scenario& sc, const std::string& run_dir) : sc_(sc) {
  const auto local = local_host_of(sc);
  if (!local) {
    std::string list;
    for (const auto& h : sc.hosts) list += (list.empty() ? "" : ", ") + h.name + " " + h.address;
    throw std::invalid_argument(
        "this machine has none of the hosts' addresses (" + list +
        "): run the orchestrator on one of them (e.g. deploy/netns/testbed exec 1 cosim run ...)");
  }
  local_ = *local;
  files_ = write_dds_host_configs(sc, run_dir);
  // Both vendors read these when their first entity is made, and children inherit them.
  for (const auto& var : files_.at(local_).environment()) {
    const auto eq = var.find('=');
    setenv(var.substr(0, eq).c_str(), var.substr(eq + 1).c_str(), 1);
  }
}

const HostSpec& RunPlacement::host_of(const ParticipantSpec& p) const {
  return *sc_.find_host(p.host.empty() ? local_ : p.host);
}

std::optional<std::vector<std::string>> RunPlacement::launch_prefix(
    const ParticipantSpec& p) const {
  const HostSpec& h = host_of(p);
  if (h.name == local_) return std::vector<std::string>{};
  if (h.launch.empty()) return std::nullopt;
  return launch_words(h, files_.at(h.name));
}

std::string RunPlacement::where(const ParticipantSpec& p) const {
  const HostSpec& h = host_of(p);
  return "host " + h.name + " (" + h.address + ")";
}

const DdsHostFiles& RunPlacement::files_of(const ParticipantSpec& p) const {
  return files_.at(host_of(p).name);
}

}  // namespace cosim
