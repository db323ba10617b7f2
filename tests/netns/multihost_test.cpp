// Several hosts for real (issue 13): cmg_multihost.yaml on three namespace hosts of the test
// bed — the orchestrator (and recorder) on host 1, plant and sensor on host 2, the controller on
// host 3 — started through each host's `launch` prefix, discovering by unicast (the test bed
// has no multicast). The recording must be byte-identical to the one-host run of
// cmg_initial_state.yaml, on every vendor, also with the controller's host behind a delayed
// link; a host nobody can reach ends the run within the join timeout, naming where.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_helpers.hpp"
#include "testbed_helpers.hpp"

using namespace cosim::testing;

namespace {

// The multi-host run on `bed` (its hosts' launch prefixes pointed at the bed's namespaces).
CommandResult run_placed(const Testbed& bed, const std::string& dds, const std::string& out,
                         const std::string& extra = "") {
  std::string cmd = bin_dir() + "/cosim run " + scenario("cmg_multihost") + " --dds " + dds +
                    " --quiet --out " + out + " " + extra;
  for (int k = 1; k <= 3; ++k)
    cmd += " --set 'hosts.h" + std::to_string(k) + ".launch=ip netns exec " + bed.ns(k) + "'";
  return bed.on_host(1, cmd, 240);
}

// cmg_multihost for 30 s with `sets`, started on host 1 of `bed` in the background.
pid_t start_placed(const Testbed& bed, const std::string& out,
                   const std::vector<std::string>& sets,
                   const std::vector<std::string>& options = {}) {
  std::vector<std::string> args = {"netns",
                                   "exec",
                                   bed.ns(1),
                                   bin_dir() + "/cosim",
                                   "run",
                                   scenario("cmg_multihost"),
                                   "--quiet",
                                   "--set",
                                   "duration=30s",
                                   "--out",
                                   out};
  args.insert(args.end(), options.begin(), options.end());
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  for (int k = 1; k <= 3; ++k)
    args.insert(args.end(),
                {"--set", "hosts.h" + std::to_string(k) + ".launch=ip netns exec " + bed.ns(k)});
  // start_background execs a path: ip from the PATH the test runs with.
  const std::string ip = run_command("sh -c 'command -v ip'").output;
  return start_background(ip.substr(0, ip.find('\n')), args, out + ".log");
}

std::string one_host_recording(const std::string& name, const std::string& duration = "3s") {
  const std::string dir = scratch_dir(name);
  const auto r = run_cosim({"run", scenario("cmg_initial_state"), "--quiet", "--set",
                            "duration=" + duration, "--out", dir});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return read_file(dir + "/plant.state.csv");
}

}  // namespace

TEST(MultiHost, ThreeHostsGiveTheOneHostBytesOnEveryVendor) {
  std::string why;
  if (!can_make_namespaces(why)) GTEST_SKIP() << why;
  Testbed bed("mh" + std::to_string(getpid()));
  ASSERT_EQ(bed.run("up --hosts 3").exit_code, 0);
  const std::string reference = one_host_recording("multihost_reference");
  for (const std::string dds : {"cyclone", "fast", "mixed"}) {
    const std::string out = scratch_dir("multihost_" + dds);
    const auto r = run_placed(bed, dds, out);
    ASSERT_EQ(r.exit_code, 0) << dds << ": " << r.output;
    EXPECT_EQ(read_file(out + "/plant.state.csv"), reference) << dds;
    const auto m = read_manifest(out);
    EXPECT_EQ(m["orchestrator"]["host"], "h1");
    for (const auto& p : m["participants"]) {
      const std::string name = p["name"];
      const std::string expected = name == "controller" ? "h3" : name == "recorder" ? "h1" : "h2";
      EXPECT_EQ(p["placed_on"], expected) << dds << " " << name;
    }
    // The per-host DDS files are in the run directory.
    EXPECT_NE(read_file(out + "/dds/h3/cyclonedds.xml").find("10.77.0.3"), std::string::npos);
    std::printf("%s: %.0f steps/s on three hosts\n", dds.c_str(), m["steps_per_s"].get<double>());
  }
}

// DDS-Security across the test bed's hosts (issue 14): the same run secured with the
// identities of `cosim pki init` (each host's processes load theirs) records the one-host bytes.
TEST(MultiHost, ASecuredRunOnThreeHostsGivesTheOneHostBytes) {
  std::string why;
  if (!can_make_namespaces(why)) GTEST_SKIP() << why;
  Testbed bed("ms" + std::to_string(getpid()));
  ASSERT_EQ(bed.run("up --hosts 3").exit_code, 0);
  const std::string reference = one_host_recording("multihost_secured_reference");
  const std::string pki = scratch_dir("multihost_pki");
  const auto made = run_cosim({"pki", "init", pki, "--scenario", scenario("cmg_multihost")});
  ASSERT_EQ(made.exit_code, 0) << made.output;
  for (const std::string dds : {"cyclone", "fast"}) {
    const std::string out = scratch_dir("multihost_secured_" + dds);
    const auto r = run_placed(bed, dds, out, "--security " + pki);
    ASSERT_EQ(r.exit_code, 0) << dds << ": " << r.output;
    EXPECT_EQ(read_file(out + "/plant.state.csv"), reference) << dds;
    EXPECT_NE(read_file(out + "/run.json").find("\"security_dir\""), std::string::npos);
  }
}

TEST(MultiHost, ADelayedLinkToTheControllerSlowsTheStepsNotTheResults) {
  std::string why;
  if (!can_make_namespaces(why)) GTEST_SKIP() << why;
  Testbed bed("md" + std::to_string(getpid()));
  for (const int delay_ms : {5, 20}) {
    ASSERT_EQ(bed.run("up --hosts 3 --delay-ms " + std::to_string(delay_ms) + " --delay-host 3")
                  .exit_code,
              0);
    // 1 s of the case at 20 ms (each step waits on the controller's host twice).
    const std::string duration = delay_ms == 20 ? "1s" : "3s";
    const std::string want =
        one_host_recording("multihost_delay_reference_" + std::to_string(delay_ms), duration);
    // Both vendors at 5 ms (a 1 s liveliness lease over a slow link: lapses are confirmed, not
    // believed); Cyclone at 20 ms.
    for (const std::string dds : {"cyclone", "fast"}) {
      if (delay_ms == 20 && dds == "fast") continue;
      const std::string out =
          scratch_dir("multihost_delay_" + std::to_string(delay_ms) + "_" + dds);
      const auto r = run_placed(bed, dds, out, "--set duration=" + duration);
      ASSERT_EQ(r.exit_code, 0) << delay_ms << " ms, " << dds << ": " << r.output;
      EXPECT_EQ(read_file(out + "/plant.state.csv"), want) << delay_ms << " ms, " << dds;
      const double rate = read_manifest(out)["steps_per_s"];
      // Two crossings of the delayed link per step (sensor -> controller -> plant).
      std::printf(
          "%s, %d ms one way to the controller's host: %.1f steps/s, %.1f ms a step (2 x %d "
          "ms on the critical path)\n",
          dds.c_str(), delay_ms, rate, 1e3 / rate, delay_ms);
    }
    ASSERT_EQ(bed.run("down").exit_code, 0);
  }
}

TEST(MultiHost, AnUnreachableHostEndsTheJoinNamingWhereItWas) {
  std::string why;
  if (!can_make_namespaces(why)) GTEST_SKIP() << why;
  Testbed bed("mu" + std::to_string(getpid()));
  ASSERT_EQ(bed.run("up --hosts 3").exit_code, 0);
  // Host 3's cable pulled: its controller starts but never meets the others.
  ASSERT_EQ(run_command("ip -n " + bed.name() + "-sw link set h3 down").exit_code, 0);
  const std::string out = scratch_dir("multihost_unreachable");
  const auto r = run_placed(bed, "cyclone", out, "--join-timeout 5");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("controller (never joined)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("placement: controller on host h3 (10.77.0.3)"), std::string::npos)
      << r.output;
  EXPECT_EQ(read_manifest(out)["status"], "aborted");
}

TEST(MultiHost, TheOrchestratorMustBeOnOneOfTheHosts) {
  // In the root namespace this machine has none of 10.77.0.1-3: refused before anything runs.
  const auto r = run_cosim({"run", scenario("cmg_multihost"), "--out", scratch_dir("mh_nohost")});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("this machine has none of the hosts' addresses"), std::string::npos)
      << r.output;
}

TEST(MultiHost, LatencyRefusesASampleSizeOutOfRange) {
  const auto r = run_cosim({"latency", "--between", "h1", "h3", "--size", "10", "--out",
                            scratch_dir("mh_size") + ".csv"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--size 10: a sample is 64 bytes"), std::string::npos) << r.output;
}

TEST(MultiHost, LatencyBetweenTwoHostsIsMeasuredAndReplayedByAChannel) {
  std::string why;
  if (!can_make_namespaces(why)) GTEST_SKIP() << why;
  Testbed bed("ml" + std::to_string(getpid()));
  ASSERT_EQ(bed.run("up --hosts 3 --delay-ms 5 --delay-host 3").exit_code, 0);
  const std::string dir = scratch_dir("multihost_latency");
  std::filesystem::create_directories(dir);
  const std::string hosts = dir + "/hosts.yaml";
  std::ofstream(hosts) << "name: hosts\nstep: 5ms\nduration: 1s\nhosts:\n"
                       << "  h1: {address: 10.77.0.1, launch: ip netns exec " << bed.ns(1)
                       << "}\n  h3: {address: 10.77.0.3, launch: ip netns exec " << bed.ns(3)
                       << "}\nparticipants:\n  recorder: {service: recorder}\n";
  const std::string file = dir + "/h1_h3.csv";
  const auto r = run_cosim(
      {"latency", "--between", "h1", "h3", "--scenario", hosts, "--count", "200", "--out", file});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("one way = round trip / 2"), std::string::npos) << r.output;
  std::printf("%s", r.output.c_str());
  // Every sample crossed the 5 ms link each way: one way can never be below 5 ms.
  std::size_t n = 0;
  for (const auto& line : lines_of(read_file(file))) {
    if (line.empty() || line[0] == '#' || line == "delay_us") continue;
    EXPECT_GE(std::stod(line), 5000.0) << line;
    ++n;
  }
  EXPECT_EQ(n, 200u);
  // A 64 KiB sample (a plan, an image) over the same link: over 40 datagrams each way.
  const std::string big = dir + "/h1_h3_64k.csv";
  const auto rb = run_cosim({"latency", "--between", "h1", "h3", "--scenario", hosts, "--count",
                             "20", "--size", "65536", "--out", big});
  ASSERT_EQ(rb.exit_code, 0) << rb.output;
  EXPECT_NE(rb.output.find("20 round trips of a 65536-byte sample"), std::string::npos)
      << rb.output;
  std::printf("%s", rb.output.c_str());
  std::size_t nb = 0;
  for (const auto& line : lines_of(read_file(big))) {
    if (line.empty() || line[0] == '#' || line == "delay_us") continue;
    EXPECT_GE(std::stod(line), 5000.0) << line;
    ++nb;
  }
  EXPECT_EQ(nb, 20u);
  // The measured link as a sensor's jitter: a deterministic experiment with that latency.
  const std::string run = dir + "/replayed";
  const auto replay = run_cosim({"run", scenario("cmg_jitter"), "--quiet", "--set",
                                 "sensor.jitter={distribution: empirical, file: " + file + "}",
                                 "--set", "sensor.loss=null", "--out", run});
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  double mean = 0;
  int rows = 0;
  const auto draws = lines_of(read_file(run + "/sensor.draws.csv"));
  ASSERT_EQ(draws.at(0).rfind("step,t,sampled_at,delay,jitter,", 0), 0u) << draws.at(0);
  for (std::size_t i = 1; i < draws.size(); ++i) {
    std::stringstream ss(draws[i]);
    std::vector<std::string> c;
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    if (c.size() > 4) mean += std::stod(c[4]), ++rows;  // the jitter column
  }
  EXPECT_GT(rows, 0);
  EXPECT_GE(mean / rows, 0.005);
}

TEST(MultiHost, ALiveSwapFromAFourthHostLandsAsIfScheduled) {
  std::string why;
  if (!can_make_namespaces(why)) GTEST_SKIP() << why;
  Testbed bed("mw" + std::to_string(getpid()));
  ASSERT_EQ(bed.run("up --hosts 4").exit_code, 0);
  const std::string standby =
      "participants.controller_b={service: cmg_time_optimal, role: controller, standby: true, "
      "host: h3, inputs: {measurement: sensor.measurement}}";
  const std::string out = scratch_dir("multihost_swap");
  const pid_t run = start_placed(bed, out, {standby, "hosts.h4={address: 10.77.0.4}"});
  ASSERT_FALSE(wait_for_run_id(out).empty()) << read_file(out + ".log");
  // Host 4 runs no participant: the request crosses the network to the orchestrator on host 1.
  const auto swap = bed.on_host(
      4, bin_dir() + "/cosim swap " + out + " --role controller --to controller_b --at-step 4000");
  EXPECT_EQ(swap.exit_code, 0) << swap.output;
  ASSERT_EQ(wait_exit(run), 0) << read_file(out + ".log");
  // The same swap scheduled, on one host.
  const std::string ref = scratch_dir("multihost_swap_reference");
  const auto r =
      run_cosim({"run", scenario("cmg_initial_state"), "--quiet", "--set", "duration=30s", "--set",
                 standby, "--set", "controller_b.host=null", "--set",
                 "swaps=[{at_step: 4000, role: controller, to: controller_b}]", "--out", ref});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_file(out + "/plant.state.csv"), read_file(ref + "/plant.state.csv"));
  int swaps = 0;
  const auto manifest = read_manifest(out);  // kept: the loop reads into it
  for (const auto& e : manifest["events"]) swaps += e["kind"] == "swap";
  EXPECT_EQ(swaps, 1);
}

// `cosim inspect` and `cosim echo` (issue 15) from a fourth host that runs no participant: the
// run directory gives them that host's DDS files (unicast discovery across the links), and what
// they read is the run's: every participant on its own host, and rows byte-identical to the
// recording, which is the one-host recording of a run nobody looked at.
TEST(MultiHost, InspectAndEchoFromAFourthHostSeeTheRunOnItsHosts) {
  std::string why;
  if (!can_make_namespaces(why)) GTEST_SKIP() << why;
  Testbed bed("mi" + std::to_string(getpid()));
  ASSERT_EQ(bed.run("up --hosts 4").exit_code, 0);
  const std::string out = scratch_dir("multihost_inspect");
  const pid_t run =
      start_placed(bed, out, {"hosts.h4={address: 10.77.0.4}", "duration=20s"}, {"--pace", "1"});
  ASSERT_TRUE(wait_for_lines(out + "/plant.state.csv", 20)) << read_file(out + ".log");
  const auto inspect = bed.on_host(4, bin_dir() + "/cosim inspect " + out);
  const auto echo = bed.on_host(4, bin_dir() + "/cosim echo " + out + " plant.state --count 40");
  ASSERT_EQ(wait_exit(run), 0) << read_file(out + ".log");
  ASSERT_EQ(inspect.exit_code, 0) << inspect.output;
  for (const std::string row : {"  plant            plant        active   ready     ",
                                "  controller       controller   active   ready     "})
    EXPECT_NE(inspect.output.find(row), std::string::npos) << inspect.output;
  EXPECT_NE(inspect.output.find("  plant.state                  CmgState"), std::string::npos)
      << inspect.output;
  ASSERT_EQ(echo.exit_code, 0) << echo.output;
  const std::string recorded = read_file(out + "/plant.state.csv");
  const auto rows = lines_of(echo.output);
  ASSERT_EQ(rows.size(), 41u) << echo.output;
  for (const auto& row : rows) EXPECT_NE(recorded.find(row + "\n"), std::string::npos) << row;
  // Looked at, the run kept the bytes of a run nobody looked at.
  EXPECT_EQ(recorded, one_host_recording("multihost_inspect_reference", "20s"));
}

TEST(MultiHost, TheTendonMoveWithItsControllerOnAnotherHostIsByteIdentical) {
  std::string why;
  if (!can_make_namespaces(why)) GTEST_SKIP() << why;
  Testbed bed("mt" + std::to_string(getpid()));
  ASSERT_EQ(bed.run("up --hosts 2").exit_code, 0);
  const std::string ref = scratch_dir("multihost_tendon_reference");
  const auto one = run_cosim({"run", scenario("tendon_move"), "--quiet", "--out", ref});
  ASSERT_EQ(one.exit_code, 0) << one.output;
  // The orchestrator, plant and recorder on host 1; the two-phase controller (planner and
  // regulator) on host 2.
  const std::string out = scratch_dir("multihost_tendon");
  const auto r = bed.on_host(
      1, bin_dir() + "/cosim run " + scenario("tendon_move") + " --quiet --out " + out +
             " --set 'hosts={h1: {address: 10.77.0.1}, h2: {address: 10.77.0.2, launch: ip netns "
             "exec " +
             bed.ns(2) + "}}' --set controller.host=h2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"plant.state.csv", "controller.command.csv"})
    EXPECT_EQ(read_file(out + "/" + f), read_file(ref + "/" + f)) << f;
}

namespace {

// cmg_multihost for 30 s on `bed` in the background; the controller's host (3) is cut off once
// the plant has recorded 1000 steps. Returns the run's exit code.
int run_and_cut_host_3(const Testbed& bed, const std::string& out,
                       const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"faults.lease=500ms"};
  all.insert(all.end(), sets.begin(), sets.end());
  const pid_t run = start_placed(bed, out, all);
  EXPECT_TRUE(wait_for_lines(out + "/plant.state.csv", 1000)) << read_file(out + ".log");
  // The cable of host 3 pulled: its processes live on, unreachable.
  EXPECT_EQ(run_command("ip -n " + bed.name() + "-sw link set h3 down").exit_code, 0);
  return wait_exit(run);
}

}  // namespace

TEST(MultiHost, AHostCutOffMidRunAbortsNamingItsHost) {
  std::string why;
  if (!can_make_namespaces(why)) GTEST_SKIP() << why;
  Testbed bed("mc" + std::to_string(getpid()));
  ASSERT_EQ(bed.run("up --hosts 3").exit_code, 0);
  const std::string out = scratch_dir("multihost_cut");
  EXPECT_NE(run_and_cut_host_3(bed, out, {}), 0) << read_file(out + ".log");
  const auto m = read_manifest(out);
  EXPECT_EQ(m["status"], "aborted");
  const std::string failure = m["failure"];
  EXPECT_NE(failure.find("'controller'"), std::string::npos) << failure;
  EXPECT_NE(failure.find("was on host h3 (10.77.0.3)"), std::string::npos) << failure;
  std::printf("failure: %s\n", failure.c_str());
  // Every completed step is on disk.
  EXPECT_GE(lines_of(read_file(out + "/plant.state.csv")).size(), 1000u);
}

TEST(MultiHost, AHostCutOffMidRunFailsOverToAStandbyOnAnotherHost) {
  std::string why;
  if (!can_make_namespaces(why)) GTEST_SKIP() << why;
  Testbed bed("mf" + std::to_string(getpid()));
  ASSERT_EQ(bed.run("up --hosts 3").exit_code, 0);
  const std::string standby =
      "participants.controller_b={service: cmg_time_optimal, role: controller, standby: true, "
      "host: h2, inputs: {measurement: sensor.measurement}}";
  const std::string out = scratch_dir("multihost_cut_failover");
  ASSERT_EQ(run_and_cut_host_3(bed, out, {standby}), 0) << read_file(out + ".log");
  const auto m = read_manifest(out);
  EXPECT_EQ(m["status"], "completed");
  int failovers = 0;
  for (const auto& e : m["events"]) failovers += e["kind"] == "failover";
  EXPECT_EQ(failovers, 1);
  // The same bytes as the undisturbed run of the same case on one host.
  const std::string ref = scratch_dir("multihost_cut_reference");
  const auto r = run_cosim(
      {"run", scenario("cmg_initial_state"), "--quiet", "--set", "duration=30s", "--out", ref});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_file(out + "/plant.state.csv"), read_file(ref + "/plant.state.csv"));
}
