#include "cosim/orchestrator/set_up_check.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <exception>

#include "cosim/core/participant_runtime.hpp"
#include "cosim/orchestrator/dds_host_config.hpp"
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

}  // namespace

void check_participant_set_ups(const Scenario& scenario, SetUpCheckScope scope) {
  const auto here = scenario.hosts.empty() ? std::nullopt : local_host_of(scenario);
  for (const auto& p : scenario.participants) {
    if (scope == SetUpCheckScope::this_host && !p.host.empty() && p.host != here) continue;
    const ServiceEntry* entry = find_linked_service(p.service);
    if (!entry || !entry->check_by_set_up) continue;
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
