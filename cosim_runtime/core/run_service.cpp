#include "cosim/core/run_service.hpp"

#include <cstdio>

#include "cosim/core/signal_flag.hpp"

namespace cosim {
namespace {

ServiceOutcome said(int code, const std::string& line) {
  std::fprintf(stderr, "%s\n", line.c_str());
  return {code, line};
}

}  // namespace

ServiceOutcome run_service(const ServiceEntry& service, const ParticipantOptions& opts,
                           const std::string& program,
                           const std::function<void(int exit_code)>& on_ended) {
  try {
    ParticipantRuntime rt(opts);
    if (rt.self().service != service.name)
      return said(kExitBadConfig, program + ": participant '" + opts.name + "' is service '" +
                                      rt.self().service + "' in the scenario, not '" +
                                      service.name + "'");
    service.configure(rt);
    const int code = rt.run();
    if (on_ended) on_ended(code);
    return {code, ""};
  } catch (const ScenarioError& e) {
    return said(kExitBadConfig, opts.name + ": " + e.what());
  } catch (const std::exception& e) {
    return said(signal_flag().raised() ? kExitInterrupted : kExitNoOrchestrator,
                opts.name + ": " + e.what());
  }
}

}  // namespace cosim
