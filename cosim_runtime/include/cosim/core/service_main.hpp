#pragma once
// The common main() of every service executable: command line (CLI11, --help), transport,
// RunConfig, the service's own set-up, run(), and exceptions mapped to exit codes (run_service).
#include "cosim/core/service_entry.hpp"

namespace cosim {

// Returns the process exit code (or leaves by _Exit, see service_main.cpp).
int service_main(int argc, char** argv, const ServiceEntry& service);

}  // namespace cosim
