#include "cosim/orchestrator/set_up_check.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>

#include "cosim/core/participant_runtime.hpp"
#include "cosim/orchestrator/dds_host_config.hpp"
#include "cosim/orchestrator/participant_command.hpp"
#include "cosim/orchestrator/shell_command.hpp"
#include "cosim/service_registry/service_registry.hpp"

namespace cosim {
namespace {

// A set-up reports what it set up ("controller: target theta = ..."), which belongs in the
// participant's log, not before the check's verdict: its stdout and stderr go to /dev/null
// while it runs.
class QuietOutput {
 public:
  QuietOutput() {
    std::fflush(nullptr);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (null < 0) return;
    for (int fd : {1, 2}) {
      saved_[fd - 1] = ::dup(fd);
      ::dup2(null, fd);
    }
    ::close(null);
  }
  ~QuietOutput() {
    std::fflush(nullptr);
    for (int fd : {1, 2})
      if (saved_[fd - 1] >= 0) {
        ::dup2(saved_[fd - 1], fd);
        ::close(saved_[fd - 1]);
      }
  }
  QuietOutput(const QuietOutput&) = delete;
  QuietOutput& operator=(const QuietOutput&) = delete;

 private:
  int saved_[2] = {-1, -1};
};

// A service this program does not link (a service file's, a python script): its own process
// checks its set-up (--check), started as the run would start it (participant_command).
void check_by_executable(const Scenario& scenario, const std::vector<Override>& overrides,
                         const ParticipantSpec& p) {
  if (!find_service(p.service)) return;
  ParticipantCommand how;
  try {
    how = participant_command(p, scenario, executable_dir());
  } catch (const std::exception&) {
    return;  // what the catalog's check_settings already refused, or the launcher will name
  }
  const std::string& exe = how.program;
  if (::access(exe.c_str(), X_OK) != 0) return;  // the launcher names it, if it is run
  std::string command;
  for (const auto& v : how.environment) command += shell_quoted(v) + " ";
  if (!how.environment.empty()) command = "env " + command;
  command += shell_quoted(exe);
  for (const auto& a : how.args) command += " " + shell_quoted(a);
  command +=
      " --name " + shell_quoted(p.name) + " --run check --check " + shell_quoted(scenario.origin);
  for (const auto& o : overrides) command += " --set " + shell_quoted(o.key + "=" + o.value);
  const ShellResult r = run_shell(command + " </dev/null");
  if (r.exit_code == 0) return;
  // Its last `error: ` line is what the participant would say when it starts.
  std::string said;
  for (std::size_t at = 0; at < r.output.size();) {
    const auto end = std::min(r.output.find('\n', at), r.output.size());
    const std::string line = r.output.substr(at, end - at);
    if (line.starts_with("error: ")) said = line.substr(7);
    at = end + 1;
  }
  if (said.empty())
    said = "participant '" + p.name + "': its set-up check (" + exe + " --check) exited with " +
           std::to_string(r.exit_code);
  const auto colon = said.find(": ");
  if (colon == std::string::npos) throw ScenarioError(p.where, said);
  throw ScenarioError(SourceLocation{said.substr(0, colon), 0, 0}, said.substr(colon + 2));
}

}  // namespace

void check_participant_set_ups(const Scenario& scenario, const std::vector<Override>& overrides,
                               SetUpCheckScope scope) {
  const auto here = scenario.hosts.empty() ? std::nullopt : local_host_of(scenario);
  for (const auto& p : scenario.participants) {
    if (scope == SetUpCheckScope::this_host && !p.host.empty() && p.host != here) continue;
    const ServiceEntry* entry = find_linked_service(p.service);
    if (!entry) {
      check_by_executable(scenario, overrides, p);
      continue;
    }
    if (!entry->check_by_set_up) continue;
    try {
      const QuietOutput quiet;
      ParticipantRuntime rt(scenario, p.name, ParticipantRuntime::CheckOnly{});
      entry->configure(rt);
      rt.check_ports_complete();
    } catch (const ScenarioError&) {
      throw;
    } catch (const std::exception& e) {
      // What the participant would print before exiting (run_service), placed at it.
      throw ScenarioError(p.where, "participant '" + p.name + "': " + e.what());
    }
  }
}

}  // namespace cosim
