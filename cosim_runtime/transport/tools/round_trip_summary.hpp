#pragma once
// The JSON summary of a set of measured round times (µs) that cosim_pingpong and cosim_udp_ring
// print, and `cosim bench` / `cosim latency` read: count, median, mean, p90, p99, min, max.
#include <algorithm>
#include <nlohmann/json.hpp>
#include <numeric>
#include <vector>

namespace cosim::tools {

inline nlohmann::json round_trip_summary(std::vector<double> rtt) {
  std::sort(rtt.begin(), rtt.end());
  const auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(q * static_cast<double>(rtt.size() - 1) + 0.5);
    return rtt[std::min(i, rtt.size() - 1)];
  };
  nlohmann::json j;
  j["count"] = rtt.size();
  j["rtt_us_median"] = at(0.5);
  j["rtt_us_mean"] = std::accumulate(rtt.begin(), rtt.end(), 0.0) / static_cast<double>(rtt.size());
  j["rtt_us_p99"] = at(0.99);
  j["rtt_us_min"] = rtt.front();
  j["rtt_us_p90"] = at(0.90);
  j["rtt_us_max"] = rtt.back();
  return j;
}

}  // namespace cosim::tools
