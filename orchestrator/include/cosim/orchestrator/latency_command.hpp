#pragma once
// `cosim latency --between A B`: the DDS latency between two hosts of a scenario's `hosts:`
// (issue 13), measured with cosim_pingpong: an echo started on B and a pinger on A, through the
// hosts' launch prefixes, with the hosts' DDS files (dds_host_config.hpp). One way is the round
// trip halved: the hosts' clocks are not compared. The distribution goes to a file a channel
// reads as `jitter: {distribution: empirical, file: FILE}`, so a measured link can be replayed
// in deterministic experiments.
#include <string>

namespace cosim {

struct LatencyRequest {
  std::string host_a, host_b;
  std::string scenario_path;  // whose hosts: (default deploy/scenarios/cmg_multihost.yaml)
  std::string dds = "cyclone";
  int count = 1000;
  int size = 64;  // bytes of sample content: 64 (the fixed fields) to 1 MiB
  std::string out_file;
};

int run_latency(const LatencyRequest& rq);  // exit code: 0, 1 (the measurement failed), 2

}  // namespace cosim
