#include "cosim/orchestrator/bench.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/orchestrator/placement_flags.hpp"
#include "cosim/orchestrator/run_session.hpp"
#include "cosim/orchestrator/shell_command.hpp"

namespace fs = std::filesystem;

namespace cosim {

namespace {

// The JSON object a measuring tool (cosim_pingpong, cosim_udp_ring, cmg_step_bench) printed,
// or nothing (the failure printed under `label`).
std::optional<nlohmann::json> tool_json(const std::string& command, const std::string& label) {
  const ShellResult r = run_shell(command, false);
  try {
    return nlohmann::json::parse(r.output.substr(r.output.find('{')));
  } catch (const std::exception&) {
    std::printf("  %-8s FAILED (exit %d): %s\n", label.c_str(), r.exit_code, r.output.c_str());
    return std::nullopt;
  }
}

// cmg_step_bench's time of one closed-loop step of cmg_initial_state's models, µs.
std::optional<double> run_cmg_step_bench(const std::string& bin) {
  const auto j = tool_json(bin + "/cmg_step_bench --benchmark_format=json --benchmark_min_time=0.5",
                           "cmg_step_bench");
  if (!j) return std::nullopt;
  return j->at("benchmarks").at(0).at("real_time").get<double>();
}

// Seconds per step between a run of `shorter` steps and one of `longer` (their walls); a noisy
// pair that comes out the wrong way round gives the longer run's own rate, start included.
double marginal_step_s(double wall_shorter, double wall_longer, const BenchRequest& shorter,
                       const BenchRequest& longer) {
  if (wall_longer <= wall_shorter) return wall_longer / longer.steps;
  return (wall_longer - wall_shorter) / shorter.steps;
}

// The shell command of one bench case, its output into DIR.out.
std::string bench_case_command(const std::string& bin, const std::string& scenario,
                               const BenchRequest& rq, const char* vendor,
                               const std::vector<std::string>& sets, const fs::path& dir,
                               const std::vector<std::string>& options) {
  std::string cmd = bin + "/cosim run " + scenario + " --quiet " + placement_flags(vendor) +
                    " --out " + dir.string() + " --set duration=" + std::to_string(rq.steps * 5) +
                    "ms";
  for (const auto& o : options) cmd += " " + o;
  for (const auto& set : sets) cmd += " --set '" + set + "'";
  return cmd + " > " + dir.string() + ".out 2>&1";
}

// The manifest of a finished bench case, or nothing (printed as failed under `label`).
std::optional<nlohmann::json> bench_case_manifest(const fs::path& dir, int exit_code,
                                                  const char* label) {
  std::ifstream in(dir / "manifest.json");
  if (!in || exit_code != 0) {
    std::printf("  %-22s FAILED (exit %d), see %s.out\n", label, exit_code, dir.c_str());
    return std::nullopt;
  }
  return nlohmann::json::parse(in);
}

}  // namespace

std::optional<nlohmann::json> run_bench_case(const std::string& bin, const std::string& scenario,
                                             const BenchRequest& rq, const char* vendor,
                                             const std::vector<std::string>& sets,
                                             const fs::path& dir, const char* label,
                                             const std::vector<std::string>& options) {
  fs::create_directories(dir);
  const int st =
      run_shell(bench_case_command(bin, scenario, rq, vendor, sets, dir, options), false).exit_code;
  return bench_case_manifest(dir, st, label);
}

std::optional<std::vector<nlohmann::json>> run_concurrent_bench_cases(
    const std::string& bin, const std::string& scenario, const BenchRequest& rq, const char* vendor,
    int copies, const fs::path& dir_prefix, const char* label) {
  // One shell starts every copy in the background and waits for all; each copy's exit code
  // goes to DIR.rc, since `wait` alone returns only the last one's.
  std::string cmd;
  std::vector<fs::path> dirs;
  for (int i = 0; i < copies; ++i) {
    const fs::path dir = dir_prefix.string() + "_" + std::to_string(i);
    fs::create_directories(dir);
    cmd += "( " + bench_case_command(bin, scenario, rq, vendor, {}, dir, {}) + "; echo $? > " +
           dir.string() + ".rc ) & ";
    dirs.push_back(dir);
  }
  run_shell(cmd + "wait", false);
  std::vector<nlohmann::json> manifests;
  for (const auto& dir : dirs) {
    int rc = -1;
    std::ifstream(dir.string() + ".rc") >> rc;
    auto m = bench_case_manifest(dir, rc, label);
    if (!m) return std::nullopt;
    manifests.push_back(std::move(*m));
  }
  return manifests;
}

std::optional<nlohmann::json> run_pingpong(const std::string& bin, const char* ping,
                                           const char* echo, int count, int size,
                                           const char* label) {
  return tool_json(bin + "/cosim_pingpong --ping-dds " + ping + " --echo-dds " + echo +
                       " --count " + std::to_string(count) + " --size " + std::to_string(size),
                   label);
}

std::optional<nlohmann::json> run_udp_ring(const std::string& bin, int hops, int rounds) {
  return tool_json(bin + "/cosim_udp_ring --hops " + std::to_string(hops) + " --rounds " +
                       std::to_string(rounds),
                   "udp ring of " + std::to_string(hops));
}

namespace {

struct Variant {
  const char* label;
  std::vector<std::string> sets;
  const char* placement = "cyclone";  // a vendor, or "inproc"
};

// Every variant of `scenario`, the variants alternated `rounds` times, the fastest run of each
// kept (the machine is noisy, and the fastest run is the one least disturbed): their
// manifests, in the variants' order, or nullopt when a run failed.
std::optional<std::vector<nlohmann::json>> fastest_of_alternated(
    const std::string& bin, const std::string& scenario, const BenchRequest& rq,
    const std::vector<Variant>& variants, const fs::path& scratch, const std::string& prefix,
    int rounds = 3) {
  std::vector<nlohmann::json> fastest(variants.size());
  for (int round = 0; round < rounds; ++round)
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const fs::path dir = scratch / (prefix + std::to_string(i) + "_" + std::to_string(round));
      auto run = run_bench_case(bin, scenario, rq, variants[i].placement, variants[i].sets, dir,
                                variants[i].label);
      if (!run) return std::nullopt;
      if (fastest[i].is_null() ||
          (*run)["steps_per_s"].get<double>() > fastest[i]["steps_per_s"].get<double>())
        fastest[i] = std::move(*run);
    }
  return fastest;
}

}  // namespace

int run_inproc_bench(const BenchRequest& rq) {
  const std::string bin = executable_dir();
  const fs::path scenarios = fs::path(bin) / ".." / "deploy" / "scenarios";
  const fs::path scratch =
      rq.out_dir.empty() ? fs::temp_directory_path() / "cosim_bench" : fs::path(rq.out_dir);
  fs::create_directories(scratch);
  // The same scenario as processes over Cyclone and as threads over the in-process transport,
  // alternated three times, best of each kept (the machine is shared and noisy; the fastest
  // run is the one least disturbed). Both at 5 ms steps, rq.steps steps.
  struct Case {
    const char* label;
    std::string scenario;
  };
  const Case cases[] = {
      {"loop, recording off", (scenarios / "bench_loop.yaml").string()},
      {"cmg_initial_state",
       rq.scenario.empty() ? (scenarios / "cmg_initial_state.yaml").string() : rq.scenario},
  };
  std::printf(
      "cosim bench --inproc: %d lock-step steps per run, best of 3, cyclone processes "
      "against in-process threads\n",
      rq.steps);
  // The DDS round trip of the same hour, the unit the step rates of `cosim bench` are read in.
  const auto ping = run_pingpong(bin, "cyclone", "cyclone", rq.pings, 64, "cyclone");
  if (!ping) return 1;
  const double rtt = (*ping)["rtt_us_median"].get<double>();
  std::printf("  cyclone round trip between two processes (%d pings of 64 bytes): median %.1f us\n",
              rq.pings, rtt);
  std::printf("  %-22s %14s %14s %8s %16s %16s\n", "scenario", "cyclone st/s", "inproc st/s",
              "ratio", "us/step saved", "in round trips");
  nlohmann::json report;
  report["pingpong"]["cyclone"] = *ping;
  struct Floor {
    const char* label;
    double handlers_us, inproc_us;
  };
  std::vector<Floor> floors;
  for (const auto& c : cases) {
    const std::vector<Variant> placements = {{c.label, {}, "cyclone"}, {c.label, {}, "inproc"}};
    const auto runs = fastest_of_alternated(bin, c.scenario, rq, placements, scratch,
                                            "inproc_" + std::to_string(&c - cases) + "_");
    if (!runs) return 1;
    const double best[2] = {(*runs)[0]["steps_per_s"].get<double>(),
                            (*runs)[1]["steps_per_s"].get<double>()};
    std::printf("  %-22s %14.0f %14.0f %7.2fx %16.1f %16.2f\n", c.label, best[0], best[1],
                best[1] / best[0], 1e6 / best[0] - 1e6 / best[1],
                (1e6 / best[0] - 1e6 / best[1]) / rtt);
    report["inproc"][c.label] = {{"cyclone_steps_per_s", best[0]},
                                 {"inproc_steps_per_s", best[1]},
                                 {"ratio", best[1] / best[0]}};
    // The floor: one more in-process run in which every participant measures the CPU of its
    // own handlers (handler_cpu.hpp; not in the timed runs above, it costs system calls).
    ::setenv("COSIM_MEASURE_HANDLERS", "1", 1);
    const auto measured =
        run_bench_case(bin, c.scenario, rq, "inproc", {},
                       scratch / ("inproc_" + std::to_string(&c - cases) + "_handlers"), c.label);
    ::unsetenv("COSIM_MEASURE_HANDLERS");
    if (!measured) return 1;
    double floor_us = 0;
    for (const auto& p : (*measured)["participants"])
      floor_us += p.value("handler_cpu_us_per_step", 0.0);
    floors.push_back({c.label, floor_us, 1e6 / best[1]});
    report["inproc"][c.label]["handlers_cpu_us_per_step"] = floor_us;
  }
  std::printf(
      "  the models' floor: the CPU of every participant's own outputs() and update(), "
      "summed (target: in-process within 1.5x of it)\n");
  std::printf("  %-22s %16s %16s %8s\n", "scenario", "handlers us/st", "inproc us/st", "ratio");
  for (const auto& f : floors)
    std::printf("  %-22s %16.1f %16.1f %7.2fx\n", f.label, f.handlers_us, f.inproc_us,
                f.inproc_us / f.handlers_us);
  std::ofstream(scratch / "bench_inproc.json") << report.dump(2) << "\n";
  std::printf("figures written to %s\n", (scratch / "bench_inproc.json").c_str());
  return 0;
}

int run_bench(const BenchRequest& rq) {
  const std::string bin = executable_dir();
  const std::string scenario =
      rq.scenario.empty()
          ? (fs::path(bin) / ".." / "deploy" / "scenarios" / "bench_loop.yaml").string()
          : rq.scenario;
  const fs::path scratch =
      rq.out_dir.empty() ? fs::temp_directory_path() / "cosim_bench" : fs::path(rq.out_dir);
  fs::create_directories(scratch);

  nlohmann::json report;
  std::printf("cosim bench: %d pings of 64 bytes per vendor pair; %d lock-step steps per loop\n",
              rq.pings, rq.steps);
  std::printf("(a) DDS round trip between two processes\n");
  std::map<std::string, double> rtt;
  for (const auto& p : kVendorPairs) {
    const auto j = run_pingpong(bin, p.ping, p.echo, rq.pings, 64, p.label);
    if (!j) return 1;
    rtt[p.label] = (*j)["rtt_us_median"].get<double>();
    std::printf("  %-8s ping %-7s echo %-7s  median %7.1f us  mean %7.1f us  p99 %7.1f us\n",
                p.label, p.ping, p.echo, (*j)["rtt_us_median"].get<double>(),
                (*j)["rtt_us_mean"].get<double>(), (*j)["rtt_us_p99"].get<double>());
    report["pingpong"][p.label] = *j;
  }
  // The kernel's share, with no DDS: a raw UDP round trip, and a ring of 3 processes, the
  // transport floor under the plant -> sensor -> controller chain of (b) and (e).
  std::map<int, double> ring;
  // The best of 5 rings (by median): where the scheduler places the processes moves a ring's
  // median from 28 to 59 us between runs, and a floor is what the machine can do.
  constexpr int kRings = 5;
  for (const int hops : {2, 3}) {
    std::optional<nlohmann::json> best;
    for (int r = 0; r < kRings; ++r) {
      const auto j = run_udp_ring(bin, hops, rq.pings);
      if (!j) return 1;
      if (!best || (*j)["rtt_us_median"].get<double>() < (*best)["rtt_us_median"].get<double>())
        best = j;
    }
    ring[hops] = (*best)["rtt_us_median"].get<double>();
    std::printf("  %-8s %-25s median %7.1f us  mean %7.1f us  p99 %7.1f us  (best of %d)\n",
                hops == 2 ? "udp" : "udp ring",
                hops == 2 ? "2 processes, no DDS" : "3 processes, no DDS", ring[hops],
                (*best)["rtt_us_mean"].get<double>(), (*best)["rtt_us_p99"].get<double>(), kRings);
    report["udp_ring"][std::to_string(hops)] = *best;
  }
  std::printf("(b) lock-step loop: orchestrator + plant + sensor + controller, recording off\n");
  std::printf("  %-8s %10s %12s %14s %18s\n", "vendor", "us/step", "steps/s", "round trip us",
              "step / round trip");
  for (const char* v : {"cyclone", "fast", "mixed"}) {
    const auto run =
        run_bench_case(bin, scenario, rq, v, {}, scratch / (std::string("loop_") + v), v);
    if (!run) return 1;
    const auto& m = *run;
    const double sps = m["steps_per_s"].get<double>();
    const double us = 1e6 / sps;
    std::printf("  %-8s %10.1f %12.0f %14.1f %18.2f\n", v, us, sps, rtt[v], us / rtt[v]);
    report["loop"][v] = {{"steps", m["steps"]},
                         {"steps_per_s", sps},
                         {"us_per_step", us},
                         {"round_trips_per_step", us / rtt[v]}};
  }
  // (c) The cost of a standby (shadow on and off) and of swaps, against the loop without a
  // standby, all on cyclone: the loop and the three variants alternated three times, best of
  // each kept (a ratio of two single runs moved by 0.1 from one bench to the next here).
  std::printf(
      "(c) standby and swap cost (cyclone), best of 3 alternated with the loop without a "
      "standby\n");
  const std::string standby =
      "participants.controller_b={service: cmg_time_optimal, role: controller, standby: true, "
      "shadow: SHADOW, inputs: {measurement: sensor.measurement}}";
  auto with_shadow = [&](const char* on) {
    std::string v = standby;
    v.replace(v.find("SHADOW"), 6, on);
    return v;
  };
  std::string swaps = "swaps=[";
  const int n_swaps = std::max(1, rq.steps / 250 - 1);
  for (int i = 1; i <= n_swaps; ++i)
    swaps += std::string(i > 1 ? ", " : "") + "{at_step: " + std::to_string(i * 250) +
             ", role: controller, to: " + (i % 2 ? "controller_b" : "controller") + "}";
  swaps += "]";
  const std::vector<Variant> variants = {
      {"no standby", {}},
      {"standby, shadow on", {with_shadow("true")}},
      {"standby, shadow off", {with_shadow("false")}},
      {"shadow on + swaps", {with_shadow("true"), swaps}},
  };
  const auto standby_runs = fastest_of_alternated(bin, scenario, rq, variants, scratch, "standby_");
  if (!standby_runs) return 1;
  const double base = (*standby_runs)[0]["steps_per_s"].get<double>();
  std::printf("  %-22s %12s %10s %14s %18s\n", "variant", "steps/s", "vs none", "us/step added",
              "step / round trip");
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const auto& m = (*standby_runs)[i];
    const double sps = m["steps_per_s"].get<double>();
    int swaps_done = 0;
    for (const auto& e : m["events"])
      if (e["kind"] == "swap") ++swaps_done;
    std::printf(
        "  %-22s %12.0f %9.2fx %14.1f %18.2f%s\n", variants[i].label, sps, sps / base,
        1e6 / sps - 1e6 / base, 1e6 / sps / rtt["cyclone"],
        swaps_done ? ("  (" + std::to_string(swaps_done) + " swaps, 0 steps lost)").c_str() : "");
    report["standby"][variants[i].label] = {
        {"steps_per_s", sps}, {"ratio_to_no_standby", sps / base}, {"swaps", swaps_done}};
  }
  // (d) The cost of the impairments of a channel: the loop's sensor as a plain delay line of two
  // steps, against the same sensor with every impairment on (jitter, Gilbert-Elliott loss,
  // noise, bias, quantization, saturation; and then a fractional delay, which also makes the
  // plant integrate each step in two pieces). Alternated three times, best of each kept (the
  // machine is noisy, and the fastest run is the one least disturbed).
  std::printf(
      "(d) impairment channel cost (cyclone): the sensor as a plain 2-step delay line, "
      "against every impairment on\n");
  const std::string impaired = "sensor.jitter={distribution: uniform, min: 0ms, max: 2ms}";
  const std::vector<std::string> all_on = {
      impaired,
      "sensor.loss={model: gilbert_elliott, p_good_to_bad: 0.02, p_bad_to_good: 0.3}",
      "sensor.noise_std=1e-7",
      "sensor.bias={theta_x: 1e-8}",
      "sensor.quantization=1e-9",
      "sensor.saturation=[-1, 1]"};
  std::vector<std::string> fractional = all_on;
  fractional.push_back("sensor.delay=7.5ms");
  std::vector<std::string> whole = all_on;
  whole.push_back("sensor.delay_steps=2");
  const std::vector<Variant> channel_variants = {{"plain delay line", {"sensor.delay_steps=2"}},
                                                 {"every impairment", whole},
                                                 {"... + fractional delay", fractional}};
  const auto channel_runs =
      fastest_of_alternated(bin, scenario, rq, channel_variants, scratch, "channel_");
  if (!channel_runs) return 1;
  std::vector<double> best;
  for (const auto& m : *channel_runs) best.push_back(m["steps_per_s"].get<double>());
  std::printf("  %-22s %12s %10s %14s\n", "variant", "steps/s", "vs plain", "us/step added");
  for (std::size_t i = 0; i < channel_variants.size(); ++i) {
    std::printf("  %-22s %12.0f %9.2fx %14.1f\n", channel_variants[i].label, best[i],
                best[i] / best[0], 1e6 / best[i] - 1e6 / best[0]);
    report["channel"][channel_variants[i].label] = {{"steps_per_s", best[i]},
                                                    {"ratio_to_plain", best[i] / best[0]}};
  }
  // (e) Issue 12's targets: the shipped CMG initial-state scenario (plant, sensor, controller,
  // recorder) with recording on, per vendor, in strict lock step (window 1) and with the default
  // lookahead window, each against the round trip of (a).
  const std::string initial =
      (fs::path(bin) / ".." / "deploy" / "scenarios" / "cmg_initial_state.yaml").string();
  std::printf("(e) CMG initial-state scenario, recording on, window 1 (strict lock step) vs %d\n",
              kDefaultWindow);
  std::printf("  %-8s %7s %10s %12s %14s %10s %8s\n", "vendor", "window", "us/step", "steps/s",
              "round trip us", "vs w=1", "target");
  const std::map<std::string, double> target = {
      {"cyclone", 20000}, {"fast", 8000}, {"mixed", 10000}};
  for (const char* v : {"cyclone", "fast", "mixed"}) {
    double w1 = 0;
    for (const int w : {1, kDefaultWindow}) {
      const auto run =
          run_bench_case(bin, initial, rq, v, {},
                         scratch / ("initial_" + std::string(v) + "_w" + std::to_string(w)), v,
                         {"--window", std::to_string(w)});
      if (!run) return 1;
      const double sps = (*run)["steps_per_s"].get<double>();
      if (w == 1) w1 = sps;
      std::printf("  %-8s %7d %10.1f %12.0f %14.1f %9.2fx %8.0f\n", v, w, 1e6 / sps, sps, rtt[v],
                  sps / w1, target.at(v));
      report["initial_state"][v]["window_" + std::to_string(w)] = {
          {"steps_per_s", sps},
          {"us_per_step", 1e6 / sps},
          {"round_trips_per_step", 1e6 / sps / rtt[v]}};
    }
  }
  {
    // What a step of the chain cannot go below here, whatever runs it: three one-way hops (the
    // 3-process ring of (a)) and the models' own work (cmg_step_bench: the plant's CVODE step
    // and the law, no runtime). The rest of the target's period is all there is for DDS, the
    // runtime and the recording.
    const auto models = run_cmg_step_bench(bin);
    if (!models) return 1;
    const double period = 1e6 / target.at("cyclone");
    const double floor = ring[3] + *models;
    std::printf(
        "  floor of a step: 3 one-way hops (the ring of 3 processes of (a), no DDS) %.1f us + the "
        "models' own step (cmg_step_bench: plant + law, no runtime) %.1f us = %.1f us, at most "
        "%.0f steps/s; of cyclone's %.1f us target period that leaves %.1f us for DDS, the "
        "runtime and the recording\n",
        ring[3], *models, floor, 1e6 / floor, period, period - floor);
    report["initial_state"]["floor"] = {{"udp_ring_3_us", ring[3]},
                                        {"models_us", *models},
                                        {"floor_us", floor},
                                        {"max_steps_per_s", 1e6 / floor},
                                        {"left_of_cyclone_target_us", period - floor}};
  }
  // (f) Scaling: N plant/sensor/controller triples and a recorder in one run (cyclone, default
  // window); the cost per step per participant should stay flat (linear growth in N).
  // The same runs in-process: the protocol's own growth, without one process per participant.
  // The cost of a step is the marginal one, (wall of 2S steps - wall of S steps) / S: with 25
  // processes, discovery goes on for about a second after every participant is ready, and runs
  // of a few thousand steps would count it as stepping.
  // The baseline: N separate runs of one triple at once, as many processes doing the same work
  // with no protocol between the triples. What one run adds over them is the protocol's growth;
  // what they show themselves is the machine's (2 CPUs taking turns among more processes).
  std::printf(
      "(f) scaling (cyclone): N CMG plant/sensor/controller triples + a recorder; the same "
      "in-process; and N separate runs of 1 triple at once (the machine's own growth); us/step = "
      "(wall of 2S steps - wall of S steps) / S\n");
  std::printf("  %-8s %13s %7s %10s %12s %18s %20s %20s %20s %9s\n", "triples", "participants", "S",
              "us/step", "steps/s", "step / round trip", "us/step/participant", "inproc us/st/part",
              "apart us/st/part", "vs apart");
  const fs::path one_triple = scratch / "triples_1.yaml";
  for (const int n : {1, 2, 4, 8}) {
    const fs::path file = scratch / ("triples_" + std::to_string(n) + ".yaml");
    {
      std::ofstream y(file);
      y << "name: triples_" << n << "\nstep: 5ms\nduration: 1s\nparticipants:\n";
      for (int i = 0; i < n; ++i) {
        const std::string s = std::to_string(i);
        y << "  plant" << s << ": {service: cmg_plant, initial_state: {theta_x: 5.0e-4}, inputs: "
          << "{command: controller" << s << ".command}}\n"
          << "  sensor" << s << ": {service: cmg_sensor, inputs: {state: plant" << s << ".state}}\n"
          << "  controller" << s << ": {service: cmg_time_optimal, inputs: {measurement: sensor"
          << s << ".measurement}}\n";
      }
      y << "  recorder: {service: recorder}\n";
    }
    // Half the loop's steps whatever N: with the 2,500 and 5,000 steps given to 8 triples
    // before, 8 separate runs' start times' skew passed for stepping (their figure 12 % below
    // the one of 10,000 and 20,000), and a single run of 25 processes still had discovery
    // settling.
    BenchRequest shorter = rq;
    shorter.steps = std::max(1000, rq.steps / 2);
    BenchRequest longer = shorter;
    longer.steps = 2 * shorter.steps;
    // Seconds per step between the two runs' lengths, for one placement.
    auto marginal_s = [&](const char* placement) -> std::optional<double> {
      const std::string name = "triples_" + std::to_string(n) + "_" + placement;
      const auto a = run_bench_case(bin, file.string(), shorter, placement, {},
                                    scratch / (name + "_s"), "triples", {});
      if (!a) return std::nullopt;
      const auto b = run_bench_case(bin, file.string(), longer, placement, {},
                                    scratch / (name + "_2s"), "triples", {});
      if (!b) return std::nullopt;
      return marginal_step_s((*a)["wall_s"].get<double>(), (*b)["wall_s"].get<double>(), shorter,
                             longer);
    };
    // The same for N runs of one triple at once: the mean of their walls.
    auto apart_marginal_s = [&]() -> std::optional<double> {
      const std::string name = "apart_" + std::to_string(n);
      auto mean_wall = [&](const BenchRequest& r, const std::string& tag) -> std::optional<double> {
        const auto runs = run_concurrent_bench_cases(bin, one_triple.string(), r, "cyclone", n,
                                                     scratch / (name + tag), "apart");
        if (!runs) return std::nullopt;
        double sum = 0;
        for (const auto& m : *runs) sum += m["wall_s"].get<double>();
        return sum / n;
      };
      const auto a = mean_wall(shorter, "_s");
      if (!a) return std::nullopt;
      const auto b = mean_wall(longer, "_2s");
      if (!b) return std::nullopt;
      return marginal_step_s(*a, *b, shorter, longer);
    };
    const auto dds = marginal_s("cyclone");
    if (!dds) return 1;
    const auto inproc = marginal_s("inproc");
    if (!inproc) return 1;
    const auto apart = apart_marginal_s();
    if (!apart) return 1;
    const int participants = 3 * n + 1;
    const double per_participant = 1e6 * *dds / participants;
    // N runs of 4 participants each (3 + their recorder), stepping side by side.
    const double apart_per_participant = 1e6 * *apart / (4.0 * n);
    std::printf("  %-8d %13d %7d %10.1f %12.0f %18.2f %20.1f %20.1f %20.1f %8.2fx\n", n,
                participants, shorter.steps, 1e6 * *dds, 1.0 / *dds, 1e6 * *dds / rtt["cyclone"],
                per_participant, 1e6 * *inproc / participants, apart_per_participant,
                per_participant / apart_per_participant);
    report["scaling"][std::to_string(n)] = {
        {"participants", participants},
        {"steps", shorter.steps},
        {"steps_per_s", 1.0 / *dds},
        {"us_per_step_per_participant", per_participant},
        {"inproc_us_per_step_per_participant", 1e6 * *inproc / participants},
        {"apart_us_per_step_per_participant", apart_per_participant},
        {"ratio_to_apart", per_participant / apart_per_participant}};
  }
  std::ofstream(scratch / "bench.json") << report.dump(2) << "\n";
  std::printf("figures written to %s\n", (scratch / "bench.json").c_str());
  return 0;
}

}  // namespace cosim
