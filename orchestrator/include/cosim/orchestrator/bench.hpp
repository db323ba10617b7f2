#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cosim {

struct BenchRequest {
  int steps = 20000;
  int pings = 2000;
  std::string scenario;      // the 4-process loop; default deploy/scenarios/bench_loop.yaml
  std::string out_dir;       // scratch run directories
  int sweep_runs = 0;        // > 0: only the sweep throughput bench (run_sweep_bench), N runs each
  bool inproc = false;       // only the in-process placement against Cyclone (run_inproc_bench)
  bool event_ports = false;  // only the event-port figures (run_event_port_bench)
  bool security = false;     // only DDS-Security on against off (run_security_bench)
};

// One `cosim run SCENARIO --quiet` of rq.steps 5 ms steps on `vendor` (placement_flags) into
// `dir`, with `--set` overrides and extra options; its manifest, or nothing (the failure printed
// under `label`, the run's output in DIR.out).
std::optional<nlohmann::json> run_bench_case(const std::string& bin, const std::string& scenario,
                                             const BenchRequest& rq, const char* vendor,
                                             const std::vector<std::string>& sets,
                                             const std::filesystem::path& dir, const char* label,
                                             const std::vector<std::string>& options = {});

// `copies` runs of the same case at once (each into DIR_PREFIX_i, its own run id): their
// manifests, or nothing if any failed (printed under `label`).
std::optional<std::vector<nlohmann::json>> run_concurrent_bench_cases(
    const std::string& bin, const std::string& scenario, const BenchRequest& rq, const char* vendor,
    int copies, const std::filesystem::path& dir_prefix, const char* label);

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

// Steps per second of the CMG initial-state case (recording on) secured with DDS-Security against
// the same run without, per vendor, best of three alternated runs each (security_bench.cpp).
int run_security_bench(const BenchRequest& request);

// The vendor pairs every bench measures: label, pinging and echoing process's vendor.
struct VendorPair {
  const char* label;
  const char* ping;
  const char* echo;
};
inline constexpr VendorPair kVendorPairs[] = {
    {"cyclone", "cyclone", "cyclone"}, {"fast", "fast", "fast"}, {"mixed", "fast", "cyclone"}};

// cosim_pingpong between a `ping` and an `echo` process (vendors), `count` round trips of
// samples of `size` bytes: its JSON result, or nothing (the failure printed under `label`).
std::optional<nlohmann::json> run_pingpong(const std::string& bin, const char* ping,
                                           const char* echo, int count, int size,
                                           const char* label);

// cosim_udp_ring: `rounds` trips of a datagram around a ring of `hops` processes over loopback
// UDP (no DDS): its JSON result, or nothing (the failure printed).
std::optional<nlohmann::json> run_udp_ring(const std::string& bin, int hops, int rounds);

// Issue 18's event ports (event_port_bench.cpp): (a) one way across DDS for a sample of the
// largest TendonPlan and of the Figure 4-1 plan, per vendor pair; (b) the cost per step of the
// tendon move with the planner as its own process, its plan port idle after step 0, against
// the single-process controller and against the same port sending a promise every step.
int run_event_port_bench(const BenchRequest& request);

}  // namespace cosim
