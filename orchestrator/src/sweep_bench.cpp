// `cosim bench --sweep-runs N`: how many short co-simulations a sweep completes per minute with
// 1, 2 and 4 runs at a time, against 1 at a time measured in the same bench, and whether a
// loaded machine made any of them fail (a run declared lost while alive is a failure here).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cosim/orchestrator/bench.hpp"
#include "cosim/orchestrator/shell_command.hpp"
#include "cosim/orchestrator/sweep_command.hpp"

namespace fs = std::filesystem;

namespace cosim {

int run_sweep_bench(const BenchRequest& rq) {
  const std::string bin = executable_dir();
  const fs::path scratch =
      rq.out_dir.empty() ? fs::temp_directory_path() / "cosim_bench" : fs::path(rq.out_dir);
  // A fresh directory per bench (a sweep skips the runs a directory already holds).
  const fs::path base = scratch / ("sweep_" + std::to_string(getpid()));
  std::printf(
      "cosim bench: sweep throughput, %d runs of cmg_initial_state.yaml (1 s, 200 steps) per "
      "setting, cyclone\n",
      rq.sweep_runs);
  std::printf("  %5s %10s %10s %12s %10s\n", "jobs", "wall s", "runs/min", "vs 1 job", "failed");
  nlohmann::json report;
  double one = 0;
  for (int jobs : {1, 2, 4}) {
    SweepRequest s;
    s.scenario_path =
        (fs::path(bin) / ".." / "deploy" / "scenarios" / "cmg_initial_state.yaml").string();
    s.grids = {"duration=1s"};
    s.seeds = rq.sweep_runs;
    s.jobs = jobs;
    s.quiet = true;
    s.summary = false;
    s.out_dir = (base / ("jobs_" + std::to_string(jobs))).string();
    const auto t0 = std::chrono::steady_clock::now();
    const SweepOutcome out = sweep(s);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (out.exit_code == 2) return 1;
    int failed = 0;
    for (const auto& r : out.rows) failed += r.value("status", "") != "completed";
    const double per_min = 60.0 * static_cast<double>(out.rows.size()) / wall;
    if (jobs == 1) one = per_min;
    std::printf("  %5d %10.1f %10.1f %11.2fx %10d\n", jobs, wall, per_min, per_min / one, failed);
    report[std::to_string(jobs)] = {{"runs", out.rows.size()},
                                    {"wall_s", wall},
                                    {"runs_per_min", per_min},
                                    {"ratio_to_1_job", per_min / one},
                                    {"failed", failed}};
  }
  std::ofstream(base / "sweep_bench.json") << report.dump(2) << "\n";
  std::printf("figures written to %s; runs in %s\n", (base / "sweep_bench.json").c_str(),
              base.c_str());
  return 0;
}

}  // namespace cosim
