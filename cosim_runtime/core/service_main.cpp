#include "cosim/core/service_main.hpp"

#include <sys/prctl.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <cstdlib>

#include "cosim/core/command_line.hpp"
#include "cosim/core/run_id.hpp"
#include "cosim/core/run_service.hpp"
#include "cosim/core/security_dir.hpp"
#include "cosim/core/signal_flag.hpp"

namespace cosim {
namespace {

int check_set_up(const ServiceEntry& service, const std::string& name, const std::string& file,
                 const std::vector<std::string>& sets) {
  try {
    std::vector<Override> overrides;
    for (const auto& s : sets) overrides.push_back(parse_override(s));
    const Scenario sc = load_scenario_file(file, overrides);
    ParticipantRuntime rt(sc, name, ParticipantRuntime::CheckOnly{});
    if (rt.self().service != service.name)
      throw ScenarioError(rt.self().where, "participant '" + name + "' is service '" +
                                               rt.self().service + "', not " + service.name);
    service.configure(rt);
    rt.check_ports_complete();
    return kExitOk;
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: participant '%s': %s\n", name.c_str(), e.what());
  }
  return kExitBadConfig;
}

}  // namespace

int service_main(int argc, char** argv, const ServiceEntry& service) {
  CLI::App app{service.about +
               "\n\nA participant of a cosim run. `cosim run` starts it; to start it by "
               "hand (another host), give the participant name and the run id that "
               "`cosim orchestrate` prints."};
  ParticipantOptions opts;
  std::string vendor = std::getenv("COSIM_DDS") ? std::getenv("COSIM_DDS") : "cyclone";
  int config_timeout_s = 30;
  bool die_with_parent = false;
  app.add_option("--name", opts.name, "participant name in the scenario")->required();
  app.add_option("--run", opts.run_id, "run id (the orchestrator prints it)")->required();
  app.add_option("--dds", vendor, "DDS vendor: fast | cyclone (default: $COSIM_DDS or cyclone)")
      ->check(CLI::IsMember({"fast", "cyclone"}));
  app.add_option("--domain", opts.domain, "DDS domain id")->capture_default_str();
  app.add_option("--config-timeout", config_timeout_s,
                 "seconds to wait for the orchestrator's run configuration")
      ->capture_default_str();
  app.add_option("--security", opts.security_dir,
                 "DDS-Security: the run's directory from `cosim pki init` (this participant's "
                 "identity is identities/NAME)");
  app.add_flag("--die-with-parent", die_with_parent,
               "exit when the launching process dies (set by cosim run)");
  std::string check_scenario;
  std::vector<std::string> check_sets;
  app.add_option("--check", check_scenario,
                 "only check: run this participant's set-up on SCENARIO (no DDS, no run; --run "
                 "is ignored), print what it refuses and exit 0 or 2 (what `cosim validate` "
                 "does for a service it does not link)");
  app.add_option("--set", check_sets, "with --check: override KEY=VALUE (repeatable)");
  if (const auto stop = parse_command_line(app, argc, argv, kExitBadConfig)) return *stop;
  if (!check_scenario.empty()) return check_set_up(service, opts.name, check_scenario, check_sets);
  // $COSIM_DDS is not checked by CLI11. A service runs on DDS only: `inproc` is a transport
  // no other process can reach, so a process on it would wait for an orchestrator it never sees.
  if (vendor == "inproc") {
    std::fprintf(stderr,
                 "error: --dds / $COSIM_DDS: inproc runs participants as threads of `cosim run "
                 "--inproc`, not as processes (expected fast or cyclone)\n");
    return kExitBadConfig;
  }
  if (vendor != "fast" && vendor != "cyclone") {
    std::fprintf(stderr,
                 "error: --dds / $COSIM_DDS: unknown DDS vendor '%s' (expected fast or cyclone)\n",
                 vendor.c_str());
    return kExitBadConfig;
  }
  opts.vendor = parse_vendor(vendor);
  if (!opts.security_dir.empty()) {
    if (const auto missing =
            missing_security_file(security_files_for(opts.security_dir, opts.name), opts.name)) {
      std::fprintf(stderr, "error: --security: cannot read %s\n", missing->c_str());
      return kExitBadConfig;
    }
  }
  if (die_with_parent) prctl(PR_SET_PDEATHSIG, SIGTERM);
  signal_flag().install();
  opts.config_timeout = std::chrono::seconds(config_timeout_s);
  if (!check_run_id(opts.run_id)) return kExitBadConfig;
  return run_service(service, opts, argv[0],
                     [](int code) {
                       if (code == kExitInterrupted || code == kExitOrchestratorLost) {
                         // The orchestrator is gone (or we were told to stop): tearing down DDS
                         // entities would wait for acknowledgements from readers that will never
                         // answer (Cyclone waits on a killed peer until its lease expires), and the
                         // issue wants us gone within a lease. Files were flushed by the service's
                         // finish handler; the kernel closes the sockets.
                         std::fflush(nullptr);
                         std::_Exit(code);
                       }
                     })
      .exit_code;
}

}  // namespace cosim
