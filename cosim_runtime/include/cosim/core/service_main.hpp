#pragma once
// The common main() of every service executable: command line (CLI11, --help), transport,
// RunConfig, the service's own set-up, run(), and exceptions mapped to exit codes.
#include <functional>
#include <string>

#include "cosim/core/participant_runtime.hpp"

namespace cosim {

// `configure` creates the ports and sets the step handlers. Returns the process exit code.
int service_main(int argc, char** argv, const std::string& service, const std::string& about,
                 const std::function<void(ParticipantRuntime&)>& configure);

}  // namespace cosim
