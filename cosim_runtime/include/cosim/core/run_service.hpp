#pragma once
// One participant from connection to exit code: the runtime (its transport, the RunConfig),
// the check that the scenario gives this participant to this service, the service's set-up,
// run(), and exceptions mapped to exit codes. A service executable (service_main) and a thread
// of `cosim run --inproc` both end their participant through here, so both end alike.
#include <functional>
#include <string>

#include "cosim/core/participant_runtime.hpp"
#include "cosim/core/service_entry.hpp"

namespace cosim {

struct ServiceOutcome {
  int exit_code = kExitOk;
  // The error line this printed on stderr ("" if none; the runtime's own lines, e.g. a failed
  // step's, are not in it).
  std::string message;
};

// `program` names the caller in the wrong-service message (argv[0] of an executable).
// `on_ended` is called with run()'s exit code while the runtime and its transport still exist:
// an executable leaves from there when tearing DDS down would wait for a dead orchestrator.
ServiceOutcome run_service(const ServiceEntry& service, const ParticipantOptions& options,
                           const std::string& program,
                           const std::function<void(int exit_code)>& on_ended = {});

}  // namespace cosim
