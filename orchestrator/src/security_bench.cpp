// cosim bench --security (issue 14): the step rate of the CMG initial-state case with recording
// on, secured with DDS-Security (identities made here by `cosim pki init`) against the same run
// without, per vendor; best of three alternated runs each (the machine is shared and noisy).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cosim/orchestrator/bench.hpp"
#include "cosim/orchestrator/shell_command.hpp"

namespace fs = std::filesystem;

namespace cosim {

int run_security_bench(const BenchRequest& rq) {
  const std::string bin = executable_dir();
  const fs::path scratch =
      rq.out_dir.empty() ? fs::temp_directory_path() / "cosim_bench" : fs::path(rq.out_dir);
  const std::string scenario =
      (fs::path(bin) / ".." / "deploy" / "scenarios" / "cmg_initial_state.yaml").string();
  const fs::path pki = scratch / "security_pki";
  fs::create_directories(scratch);
  const ShellResult made = run_shell(bin + "/cosim pki init " + shell_quoted(pki.string()) +
                                     " --scenario " + shell_quoted(scenario));
  if (made.exit_code != 0) {
    std::printf("cosim pki init failed: %s\n", made.output.c_str());
    return 1;
  }
  std::printf(
      "cosim bench --security: cmg_initial_state.yaml, %d steps, recording on; best of 3 "
      "alternated runs\n",
      rq.steps);
  std::printf("  %-8s %14s %14s %10s\n", "vendor", "off steps/s", "secured steps/s", "ratio");
  nlohmann::json report;
  for (const char* vendor : {"cyclone", "fast"}) {
    double best[2] = {0, 0};
    for (int round = 0; round < 3; ++round)
      for (int secured = 0; secured < 2; ++secured) {
        const fs::path dir = scratch / ("security_" + std::string(vendor) + "_" +
                                        std::to_string(secured) + "_" + std::to_string(round));
        const std::vector<std::string> options =
            secured ? std::vector<std::string>{"--security", shell_quoted(pki.string())}
                    : std::vector<std::string>{};
        const auto run = run_bench_case(bin, scenario, rq, vendor, {}, dir,
                                        secured ? "secured" : "off", options);
        if (!run) return 1;
        best[secured] = std::max(best[secured], (*run)["steps_per_s"].get<double>());
      }
    std::printf("  %-8s %14.0f %14.0f %9.2fx\n", vendor, best[0], best[1], best[1] / best[0]);
    report[vendor] = {{"off_steps_per_s", best[0]},
                      {"secured_steps_per_s", best[1]},
                      {"ratio", best[1] / best[0]}};
  }
  std::ofstream(scratch / "bench_security.json") << report.dump(2) << "\n";
  std::printf("figures written to %s\n", (scratch / "bench_security.json").c_str());
  return 0;
}

}  // namespace cosim
