#pragma once
#include <string>

namespace cosim {

struct BenchRequest {
  int steps = 20000;
  int pings = 2000;
  std::string scenario;  // the 4-process loop; default deploy/scenarios/bench_loop.yaml
  std::string out_dir;   // scratch run directories
};

// Measures (a) the DDS round trip between two processes per vendor pair and (b) the lock-step
// rate of the demo loop per vendor, and prints both with their ratio. Returns an exit code.
int run_bench(const BenchRequest& request);

}  // namespace cosim
