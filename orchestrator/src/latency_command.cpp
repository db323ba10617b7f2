#include "cosim/orchestrator/latency_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "cosim/orchestrator/dds_host_config.hpp"
#include "cosim/orchestrator/process_launcher.hpp"
#include "cosim/orchestrator/shell_command.hpp"

namespace fs = std::filesystem;

namespace cosim {
int run_latency(const LatencyRequest& rq) {
  const std::string bin = executable_dir();
  const std::string path =
      rq.scenario_path.empty()
          ? (fs::path(bin) / ".." / "deploy" / "scenarios" / "cmg_multihost.yaml").string()
          : rq.scenario_path;
  Scenario sc;
  try {
    sc = load_scenario_file(path);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  const HostSpec* a = sc.find_host(rq.host_a);
  const HostSpec* b = sc.find_host(rq.host_b);
  for (const auto& [name, h] : {std::pair{rq.host_a, a}, std::pair{rq.host_b, b}})
    if (!h) {
      std::fprintf(stderr, "error: --between: '%s' is not a host of %s\n", name.c_str(),
                   path.c_str());
      return 2;
    }
  if (rq.count < 1) {
    std::fprintf(stderr, "error: --count must be >= 1\n");
    return 2;
  }
  if (rq.size < 64 || rq.size > (1 << 20)) {
    std::fprintf(stderr,
                 "error: --size %d: a sample is 64 bytes (its fixed fields) to 1048576 bytes\n",
                 rq.size);
    return 2;
  }
  const fs::path work = fs::path(rq.out_file).parent_path().empty()
                            ? fs::path(rq.out_file + ".d")
                            : fs::path(rq.out_file).parent_path() /
                                  (fs::path(rq.out_file).filename().string() + ".d");
  std::map<std::string, DdsHostFiles> files;
  try {
    files = write_dds_host_configs(sc, work.string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  std::random_device rd;
  const std::string partition =
      "latency_" + std::to_string(getpid()) + "_" + std::to_string(rd() % 100000000);
  const std::string pingpong = bin + "/cosim_pingpong";
  std::printf("cosim latency: %s (%s) -> %s (%s), %s, %d round trips of a %d-byte sample\n",
              a->name.c_str(), a->address.c_str(), b->name.c_str(), b->address.c_str(),
              rq.dds.c_str(), rq.count, rq.size);
  std::fflush(stdout);
  ProcessLauncher launcher;
  try {
    launcher.start("echo", pingpong, {"--echo", "--echo-dds", rq.dds, "--partition", partition},
                   (work / "echo.log").string(), launch_words(*b, files.at(b->name)));
    launcher.start("ping", pingpong,
                   {"--no-spawn", "--ping-dds", rq.dds, "--echo-dds", rq.dds, "--partition",
                    partition, "--count", std::to_string(rq.count), "--size",
                    std::to_string(rq.size), "--samples", fs::absolute(rq.out_file).string()},
                   (work / "ping.log").string(), launch_words(*a, files.at(a->name)));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  // The pinger ends by itself (it stops the echo); its timeouts bound this wait.
  std::optional<ChildProcess> ping;
  while (!ping) {
    for (const auto& c : launcher.poll())
      if (c.name == "ping") ping = c;
    if (!ping) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  launcher.stop_all(std::chrono::milliseconds(3000));
  std::ifstream log(ping->log_path);
  std::string line, json;
  while (std::getline(log, line))
    if (!line.empty() && line.front() == '{') json = line;
  if (ping->exit_code != 0 || json.empty()) {
    std::fprintf(stderr, "error: the measurement failed (exit %d): %s\n", ping->exit_code,
                 last_line_of(ping->log_path).c_str());
    return 1;
  }
  const auto j = nlohmann::json::parse(json);
  auto half = [&](const char* k) { return j[k].get<double>() / 2.0; };
  std::printf("one way = round trip / 2 (the hosts' clocks are not compared), us:\n");
  std::printf("  min %.1f  median %.1f  mean %.1f  p90 %.1f  p99 %.1f  max %.1f\n",
              half("rtt_us_min"), half("rtt_us_median"), half("rtt_us_mean"), half("rtt_us_p90"),
              half("rtt_us_p99"), half("rtt_us_max"));
  std::printf("distribution: %s (use: jitter: {distribution: empirical, file: %s})\n",
              rq.out_file.c_str(), rq.out_file.c_str());
  return 0;
}

}  // namespace cosim
