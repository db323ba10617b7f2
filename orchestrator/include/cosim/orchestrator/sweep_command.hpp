#pragma once
// `cosim sweep`: parameter and seed sweeps, and bisection on a stability boundary, as real,
// isolated co-simulations (each point is a `cosim run` of its own, with its own run id and so its
// own DDS partition), `jobs` of them at a time. See sweep_plan.hpp for what is run and read.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cosim {

struct SweepRequest {
  std::string scenario_path;
  std::vector<std::string> grids;  // KEY=V1,V2,...
  int seeds = 0;                   // 1..N; 0 = the scenario's own seed
  std::string seed_list;           // "1,5,9" (instead of seeds)
  std::vector<std::string> sets;   // KEY=VALUE for every run
  int jobs = 0;                    // 0 = the machine's cores
  std::string dds = "cyclone";
  std::string out_dir;
  std::string plot;    // METRIC[:KEY]
  std::string bisect;  // KEY=LO:HI
  std::string tol;
  std::string until;  // METRIC OP VALUE
  bool quiet = false;
  bool summary = true;  // the summary table and the closing line (the benches turn them off)
};

// exit_code: 0 when every run completed (a bisection: when it found the boundary), 1 when some
// run did not (its row says why), 2 for bad input (nothing run).
struct SweepOutcome {
  int exit_code = 0;
  std::vector<nlohmann::json> rows;  // a grid sweep: results.csv's rows, in point order
  nlohmann::json bisect;             // a bisection that found the boundary: bisect.json
};

// What `cosim sweep` does, for the studies that are presets over it (orchestrator/studies).
SweepOutcome sweep(const SweepRequest& rq);
int run_sweep(const SweepRequest& rq);  // sweep(rq).exit_code

}  // namespace cosim
