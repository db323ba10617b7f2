#pragma once
// The raw round trip of a test-bed link, below DDS: a UDP echo on one host and a pinger on
// another (what `ping` would give, without needing iputils in the namespaces), so a DDS figure
// can be read against the network it ran on.
#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace cosim::netns {

// Echoes every datagram back to its sender until `stop` is set; throws when the port is taken.
void run_udp_echo(int port, const std::atomic<bool>& stop);

struct PingSettings {
  std::string address;
  int port = 47000;
  int count = 100;
  int size = 64;          // bytes per datagram (>= 16)
  int timeout_ms = 2000;  // a reply later than this counts as lost
};

// {"count", "lost", "rtt_us_min", "rtt_us_median", "rtt_us_mean", "rtt_us_p99", "rtt_us_max"}
nlohmann::json run_udp_ping(const PingSettings& s);

}  // namespace cosim::netns
