#include "cosim/orchestrator/bench.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cosim/orchestrator/shell_command.hpp"

namespace fs = std::filesystem;

namespace cosim {

int run_bench(const BenchRequest& rq) {
  const std::string bin = executable_dir();
  const std::string scenario =
      rq.scenario.empty()
          ? (fs::path(bin) / ".." / "deploy" / "scenarios" / "bench_loop.yaml").string()
          : rq.scenario;
  const fs::path scratch =
      rq.out_dir.empty() ? fs::temp_directory_path() / "cosim_bench" : fs::path(rq.out_dir);
  fs::create_directories(scratch);

  struct Pair {
    const char* label;
    const char* ping;
    const char* echo;
  };
  const Pair pairs[] = {
      {"cyclone", "cyclone", "cyclone"}, {"fast", "fast", "fast"}, {"mixed", "fast", "cyclone"}};
  nlohmann::json report;
  std::printf("cosim bench: %d pings of 64 bytes per vendor pair; %d lock-step steps per loop\n",
              rq.pings, rq.steps);
  std::printf("(a) DDS round trip between two processes\n");
  std::map<std::string, double> rtt;
  for (const auto& p : pairs) {
    const ShellResult r = run_shell(bin + "/cosim_pingpong --ping-dds " + p.ping + " --echo-dds " +
                                        p.echo + " --count " + std::to_string(rq.pings),
                                    false);
    const std::string& out = r.output;
    const int st = r.exit_code;
    try {
      const auto j = nlohmann::json::parse(out.substr(out.find('{')));
      rtt[p.label] = j["rtt_us_median"].get<double>();
      std::printf("  %-8s ping %-7s echo %-7s  median %7.1f us  mean %7.1f us  p99 %7.1f us\n",
                  p.label, p.ping, p.echo, j["rtt_us_median"].get<double>(),
                  j["rtt_us_mean"].get<double>(), j["rtt_us_p99"].get<double>());
      report["pingpong"][p.label] = j;
    } catch (const std::exception&) {
      std::printf("  %-8s FAILED (exit %d): %s\n", p.label, st, out.c_str());
      return 1;
    }
  }
  std::printf("(b) lock-step loop: orchestrator + plant + sensor + controller, recording off\n");
  std::printf("  %-8s %10s %12s %14s %18s\n", "vendor", "us/step", "steps/s", "round trip us",
              "step / round trip");
  for (const char* v : {"cyclone", "fast", "mixed"}) {
    const fs::path dir = scratch / (std::string("loop_") + v);
    const std::string cmd = bin + "/cosim run " + scenario + " --quiet --dds " + v + " --out " +
                            dir.string() + " --set duration=" + std::to_string(rq.steps * 5) +
                            "ms > " + (dir.string() + ".out") + " 2>&1";
    fs::create_directories(dir);
    const int st = run_shell(cmd, false).exit_code;
    std::ifstream in(dir / "manifest.json");
    if (!in || st != 0) {
      std::printf("  %-8s FAILED (exit %d), see %s.out\n", v, st, dir.c_str());
      return 1;
    }
    const auto m = nlohmann::json::parse(in);
    const double sps = m["steps_per_s"].get<double>();
    const double us = 1e6 / sps;
    std::printf("  %-8s %10.1f %12.0f %14.1f %18.2f\n", v, us, sps, rtt[v], us / rtt[v]);
    report["loop"][v] = {{"steps", m["steps"]},
                         {"steps_per_s", sps},
                         {"us_per_step", us},
                         {"round_trips_per_step", us / rtt[v]}};
  }
  std::ofstream(scratch / "bench.json") << report.dump(2) << "\n";
  std::printf("figures written to %s\n", (scratch / "bench.json").c_str());
  return 0;
}

}  // namespace cosim
