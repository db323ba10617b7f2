#pragma once
#include <string>

namespace cosim {

struct BenchRequest {
  int steps = 20000;
  int pings = 2000;
  std::string scenario;  // the 4-process loop; default deploy/scenarios/bench_loop.yaml
  std::string out_dir;   // scratch run directories
  int sweep_runs = 0;    // > 0: only the sweep throughput bench (run_sweep_bench), N runs each
  bool inproc = false;   // only the in-process placement against Cyclone (run_inproc_bench)
};

// Measures (a) the DDS round trip between two processes per vendor pair and (b) the lock-step
// rate of the demo loop per vendor, and prints both with their ratio. Returns an exit code.
int run_bench(const BenchRequest& request);

// Runs per minute of a `cosim sweep` of request.sweep_runs short runs at 1, 2 and 4 jobs, with
// the ratio to 1 job measured in the same bench, and how many runs failed (sweep_bench.cpp).
int run_sweep_bench(const BenchRequest& request);

// Steps per second of the loop (recording off) and of the CMG initial-state scenario (or
// request.scenario; recording on) as Cyclone processes and as in-process threads
// (`cosim run --inproc`), best of three alternated runs each, with their ratio.
int run_inproc_bench(const BenchRequest& request);

}  // namespace cosim
