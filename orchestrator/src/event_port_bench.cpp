// cosim bench --event-ports (issue 18): what an event port costs. (a) A TendonPlan crossing
// DDS: the one-way time (round trip / 2, cosim_pingpong) of a sample the size of the largest
// plan the wire type carries and of the Figure 4-1 plan, per vendor pair, against the 5 ms step.
// (b) The tendon move with the planner as its own process, whose plan port is idle after
// step 0, against: the single-process controller (one process fewer); the same processes with
// the single-process controller, which reads no plan (the planner still runs and steps, nobody
// waits on its port: the run without the event port); and the same port made to send a
// promise-only sample every step (`planner.promise=step`, what a port without promises would
// cost). Best of three alternated runs each (the machine is shared and noisy).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "cosim/orchestrator/bench.hpp"
#include "cosim/orchestrator/shell_command.hpp"
#include "cosim/types/tendon_types.hpp"

namespace fs = std::filesystem;

namespace cosim {
namespace {

// Bytes of a TendonPlan of `cells` cells on the wire, rounded up: the header (at most 64 with
// a short participant name), 38 fixed doubles, the sequence length and 4 doubles per cell.
int plan_bytes(int cells) { return 64 + 38 * 8 + 4 + 32 * cells; }

// The planner's `event_port` event of a run: samples sent on its plan port (values, promises).
std::pair<long, long> plan_port_samples(const nlohmann::json& manifest) {
  for (const auto& e : manifest.value("events", nlohmann::json::array())) {
    if (e.value("kind", "") != "event_port" || e.value("participant", "") != "planner") continue;
    // "plan: N value(s), M promise-only sample(s) in S steps" (EventOutput::summary)
    const std::string d = e.value("detail", "");
    long values = -1, promises = -1;
    std::sscanf(d.c_str(), "plan: %ld", &values);
    const auto comma = d.find(", ");
    if (comma != std::string::npos) std::sscanf(d.c_str() + comma + 2, "%ld", &promises);
    return {values, promises};
  }
  return {-1, -1};
}

}  // namespace

int run_event_port_bench(const BenchRequest& rq) {
  const std::string bin = executable_dir();
  const fs::path scenarios = fs::path(bin) / ".." / "deploy" / "scenarios";
  const fs::path scratch =
      rq.out_dir.empty() ? fs::temp_directory_path() / "cosim_bench" : fs::path(rq.out_dir);
  fs::create_directories(scratch);
  nlohmann::json report;

  std::printf("cosim bench --event-ports: %d pings per size and vendor pair; %d steps per run\n",
              rq.pings, rq.steps);
  std::printf("(a) a TendonPlan across DDS, one way (round trip / 2), against the 5000 us step\n");
  std::printf("  %-8s %7s %8s %12s %10s %10s\n", "pair", "cells", "bytes", "median us", "p99 us",
              "max us");
  for (const int cells : {45, static_cast<int>(kMaxPlanCells)}) {
    for (const auto& p : kVendorPairs) {
      const int bytes = plan_bytes(cells);
      const auto j = run_pingpong(bin, p.ping, p.echo, rq.pings, bytes, p.label);
      if (!j) return 1;
      const double med = (*j)["rtt_us_median"].get<double>() / 2;
      const double p99 = (*j)["rtt_us_p99"].get<double>() / 2;
      const double max = (*j)["rtt_us_max"].get<double>() / 2;
      std::printf("  %-8s %7d %8d %12.1f %10.1f %10.1f\n", p.label, cells, bytes, med, p99, max);
      report["plan_one_way"][p.label][std::to_string(cells)] = {
          {"bytes", bytes}, {"median_us", med}, {"p99_us", p99}, {"max_us", max}};
    }
  }

  std::printf("(b) the tendon move, %d steps, recording on, cyclone: best of 3 alternated runs\n",
              rq.steps);
  struct Case {
    const char* label;
    const char* scenario;
    std::vector<std::string> sets;
  };
  const std::vector<Case> cases = {
      {"one process", "tendon_move.yaml", {}},
      {"planner, idle port", "tendon_move_planner.yaml", {}},
      {"planner, plan not read",
       "tendon_move_planner.yaml",
       {"controller.service=tendon_two_phase", "controller.inputs={state: plant.state}",
        "controller.target={alpha: 30, beta: 45, psi: 0}"}},
      {"planner, promise/step", "tendon_move_planner.yaml", {"planner.promise=step"}}};
  std::vector<double> best(cases.size(), 0.0);
  std::vector<std::pair<long, long>> samples(cases.size());
  for (int round = 0; round < 3; ++round) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const fs::path dir =
          scratch / ("event_ports_" + std::to_string(i) + "_" + std::to_string(round));
      const auto run = run_bench_case(bin, (scenarios / cases[i].scenario).string(), rq, "cyclone",
                                      cases[i].sets, dir, cases[i].label);
      if (!run) return 1;
      best[i] = std::max(best[i], (*run)["steps_per_s"].get<double>());
      samples[i] = plan_port_samples(*run);
    }
  }
  std::printf("  %-22s %10s %10s %16s %14s\n", "case", "us/step", "steps/s", "plan samples",
              "vs idle port");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    char plan[48] = "-";
    if (samples[i].first >= 0)
      std::snprintf(plan, sizeof plan, "%ld + %ld", samples[i].first, samples[i].second);
    std::printf("  %-22s %10.1f %10.0f %16s %13.2fx\n", cases[i].label, 1e6 / best[i], best[i],
                plan, best[i] / best[1]);
    report["idle_port"][cases[i].label] = {{"steps_per_s", best[i]},
                                           {"us_per_step", 1e6 / best[i]},
                                           {"plan_values", samples[i].first},
                                           {"plan_promise_only", samples[i].second}};
  }
  std::printf("  (plan samples: values + promise-only samples sent on planner.plan in the run)\n");
  std::ofstream(scratch / "event_ports.json") << report.dump(2) << "\n";
  std::printf("figures written to %s\n", (scratch / "event_ports.json").c_str());
  return 0;
}

}  // namespace cosim
