// Live swap, failover and faults with real processes (issue 6): every test launches `cosim`
// and its participants as separate processes over DDS, and checks what lands on disk.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace cosim::testing;

namespace {

pid_t start_cosim(const std::vector<std::string>& args, const std::string& log) {
  return start_background(bin_dir() + "/cosim", args, log);
}

std::size_t rows_of(const std::string& csv) {
  std::ifstream in(csv);
  return static_cast<std::size_t>(
      std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
}

int participant_pid(const std::string& run_id, const std::string& name) {
  const auto pids = processes_matching("--name " + name + " --run " + run_id);
  return pids.empty() ? -1 : pids.front();
}

// Every participant of a run carries `--run ID` on its command line, so the run's participant
// processes are the ones matching its run id (the orchestrator is waited for by pid).
bool wait_gone(const std::string& run_id, std::chrono::milliseconds within) {
  const auto deadline = std::chrono::steady_clock::now() + within;
  while (std::chrono::steady_clock::now() < deadline) {
    if (processes_matching(run_id).empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::string left;
  for (int pid : processes_matching(run_id)) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline");
    std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    left += "\n  pid " + std::to_string(pid) + ": " + cmd;
  }
  if (!left.empty()) ADD_FAILURE() << "still running:" << left;
  return left.empty();
}

// Once the run in `dir` has recorded more than `rows` plant rows, kill -9 its participant
// `name`; returns the pid killed (-1 if not found).
int kill_participant_after(const std::string& dir, std::size_t rows, const std::string& name) {
  const std::string run_id = wait_for_run_id(dir);
  if (run_id.empty() || !wait_for_lines(dir + "/plant.state.csv", rows)) return -1;
  const int victim = participant_pid(run_id, name);
  if (victim > 0) ::kill(victim, SIGKILL);
  return victim;
}

// A reference recording: the scenario without swaps or faults.
const std::string& reference_run(const std::string& name, const std::vector<std::string>& sets) {
  static std::map<std::string, std::string> done;
  std::string key = name;
  for (const auto& s : sets) key += " " + s;
  auto it = done.find(key);
  if (it != done.end()) return it->second;
  const std::string dir = scratch_dir("ref_" + std::to_string(done.size()) + "_" + name);
  std::vector<std::string> args = {"run", scenario(name), "--out", dir, "--quiet"};
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const auto r = run_cosim(args);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return done[key] = dir;
}

}  // namespace

TEST(LiveSwap, SameServiceSwapAtStep200LeavesThePlantRecordingByteIdentical) {
  const std::string& ref = reference_run("cmg_swap", {"swaps=[]"});
  const std::string dir = scratch_dir("swap_same");
  const auto r = run_cosim({"run", scenario("cmg_swap"), "--out", dir, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_file(dir + "/plant.state.csv"), read_file(ref + "/plant.state.csv"));
  EXPECT_EQ(read_file(dir + "/plant.saturation.csv"), read_file(ref + "/plant.saturation.csv"));
  const auto m = read_manifest(dir);
  const auto swaps = events_of_kind(m, "swap");
  ASSERT_EQ(swaps.size(), 1u) << m["events"].dump(1);
  EXPECT_EQ(swaps[0]["step"], 200);  // at: 1s with 5 ms steps
  EXPECT_EQ(swaps[0]["from"], "controller");
  EXPECT_EQ(swaps[0]["to"], "controller_b");
  EXPECT_EQ(swaps[0]["mode"], "scheduled");
  EXPECT_GT(swaps[0]["handover_bytes"].get<int>(), 0);  // same service: the blob travels
  // Each instance's own recording says when it was the standby (shadow = 1).
  const auto a = shadow_column(dir + "/controller.command.csv");
  const auto b = shadow_column(dir + "/controller_b.command.csv");
  ASSERT_EQ(a.size(), 600u);
  ASSERT_EQ(b.size(), 600u);
  for (std::size_t k = 0; k < 600; ++k) {
    EXPECT_EQ(a[k], k < 200 ? 0 : 1) << "controller, step " << k;
    EXPECT_EQ(b[k], k < 200 ? 1 : 0) << "controller_b, step " << k;
  }
  EXPECT_TRUE(events_of_kind(m, "stray").empty()) << m["events"].dump(1);
}

TEST(LiveSwap, TimeOptimalToTimeEnergyAtOneSecondRecordsTheShadowAndTakesEffect) {
  const std::string& ref = reference_run("cmg_swap", {"swaps=[]"});
  const std::string dir = scratch_dir("swap_energy");
  // k_bar = 0.2 s/(ft-lb): an energy weighting that changes the commands (k_bar = 0 is the
  // time-optimal law itself).
  const auto r =
      run_cosim({"run", scenario("cmg_swap"), "--out", dir, "--quiet", "--set",
                 "controller_b.service=cmg_time_energy", "--set", "controller_b.k_bar=0.2"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  const auto swaps = events_of_kind(m, "swap");
  ASSERT_EQ(swaps.size(), 1u);
  EXPECT_EQ(swaps[0]["step"], 200);
  EXPECT_EQ(swaps[0]["handover_bytes"], 0);  // another service starts from the measurement
  // Before the swap, the standby's shadow output is on disk and is its own law's.
  const auto shadow = lines_of(read_file(dir + "/controller_b.command.csv"));
  const auto active = lines_of(read_file(dir + "/controller.command.csv"));
  ASSERT_GT(shadow.size(), 200u);
  int differing = 0;
  for (std::size_t row = 1; row <= 200; ++row) {
    EXPECT_EQ(shadow[row].back(), '1') << shadow[row];
    if (shadow[row].substr(0, shadow[row].size() - 2) !=
        active[row].substr(0, active[row].size() - 2))
      ++differing;
  }
  EXPECT_GT(differing, 0) << "the time+energy law computed the same commands as time-optimal";
  // The plant saw the time-optimal law up to step 199, then the time+energy law.
  const auto plant = lines_of(read_file(dir + "/plant.state.csv"));
  const auto plant_ref = lines_of(read_file(ref + "/plant.state.csv"));
  ASSERT_EQ(plant.size(), plant_ref.size());
  for (std::size_t row = 1; row <= 201; ++row) EXPECT_EQ(plant[row], plant_ref[row]) << row;
  EXPECT_NE(plant.back(), plant_ref.back());
}

TEST(LiveSwap, StrictSwapToAnotherServiceIsRefusedAndTheRunGoesOnUnchanged) {
  const std::string& ref = reference_run("cmg_swap", {"swaps=[]"});
  const std::string dir = scratch_dir("swap_strict");
  const auto r = run_cosim({"run", scenario("cmg_swap"), "--out", dir, "--quiet", "--set",
                            "controller_b.service=cmg_time_energy", "--set",
                            "swaps=[{at: 1s, role: controller, to: controller_b, strict: true}]"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_manifest(dir);
  EXPECT_TRUE(events_of_kind(m, "swap").empty());
  const auto refused = events_of_kind(m, "swap_refused");
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_NE(refused[0]["detail"].get<std::string>().find("cannot hand its state"),
            std::string::npos);
  EXPECT_EQ(read_file(dir + "/plant.state.csv"), read_file(ref + "/plant.state.csv"));
}

TEST(LiveSwap, CosimSwapAsksTheRunningOrchestratorOverDds) {
  const std::vector<std::string> sets = {"swaps=[]", "duration=60s"};
  const std::string& ref = reference_run("cmg_swap", sets);
  const std::string dir = scratch_dir("swap_live");
  const pid_t pid = start_cosim(
      {"run", scenario("cmg_swap"), "--out", dir, "--quiet", "--set", sets[0], "--set", sets[1]},
      dir + ".log");
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 50)) << read_file(dir + ".log");
  // A step already behind the run is refused, with the reason; a step ahead is applied there.
  const auto late = run_command(bin_dir() + "/cosim swap '" + dir +
                                "' --role controller --to controller_b --at-step 1");
  EXPECT_EQ(late.exit_code, 1) << late.output;
  EXPECT_NE(late.output.find("already started"), std::string::npos) << late.output;
  const auto unknown =
      run_command(bin_dir() + "/cosim swap '" + dir + "' --role controller --to nobody");
  EXPECT_EQ(unknown.exit_code, 1) << unknown.output;
  EXPECT_NE(unknown.output.find("'nobody' is not a participant"), std::string::npos);
  // By its run id (not its directory): the answer still says when, from the run's config.
  const auto ok = run_command(bin_dir() + "/cosim swap " + wait_for_run_id(dir) +
                              " --role controller --to controller_b --at-step 11000");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("from step 11000 (t = 55 s)"), std::string::npos) << ok.output;
  EXPECT_EQ(wait_exit(pid), 0) << read_file(dir + ".log");
  const auto m = read_manifest(dir);
  const auto swaps = events_of_kind(m, "swap");
  ASSERT_EQ(swaps.size(), 1u) << m["events"].dump(1);
  EXPECT_EQ(swaps[0]["step"], 11000);
  EXPECT_EQ(swaps[0]["mode"], "requested");
  EXPECT_EQ(read_file(dir + "/plant.state.csv"), read_file(ref + "/plant.state.csv"));
}

TEST(Failover, Kill9OfTheActiveControllerAtARandomStepLeavesThePlantRecordingByteIdentical) {
  const std::vector<std::string> sets = {"duration=20s"};
  const std::string& ref = reference_run("cmg_failover", sets);
  std::random_device rd;
  const std::size_t kill_after = 100 + rd() % 2900;  // somewhere in the first 15 s of 20
  const std::string dir = scratch_dir("failover");
  const pid_t pid = start_cosim(
      {"run", scenario("cmg_failover"), "--out", dir, "--quiet", "--set", sets[0]}, dir + ".log");
  ASSERT_GT(kill_participant_after(dir, kill_after, "controller"), 0) << read_file(dir + ".log");
  EXPECT_EQ(wait_exit(pid), 0) << read_file(dir + ".log");
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  const auto fo = events_of_kind(m, "failover");
  ASSERT_EQ(fo.size(), 1u) << m["events"].dump(1);
  EXPECT_EQ(fo[0]["from"], "controller");
  EXPECT_EQ(fo[0]["to"], "controller_b");
  EXPECT_NE(fo[0]["detail"].get<std::string>().find("killed by signal 9"), std::string::npos);
  EXPECT_EQ(read_file(dir + "/plant.state.csv"), read_file(ref + "/plant.state.csv"))
      << "killed after " << kill_after << " rows, failover at step " << fo[0]["step"];
}

TEST(Failover, Kill9WithASilentStandbyInAWindowLeavesThePlantRecordingByteIdentical) {
  // shadow: false publishes nothing while standby; inside a lookahead window of 32 it may have
  // computed several steps past where the failover lands, and sends all of them when promoted.
  const std::vector<std::string> sets = {"duration=20s", "controller_b.shadow=false"};
  const std::string& ref = reference_run("cmg_failover", {"duration=20s"});
  std::random_device rd;
  const std::size_t kill_after = 100 + rd() % 2900;
  const std::string dir = scratch_dir("failover_silent");
  const pid_t pid = start_cosim({"run", scenario("cmg_failover"), "--out", dir, "--quiet", "--set",
                                 sets[0], "--set", sets[1]},
                                dir + ".log");
  ASSERT_GT(kill_participant_after(dir, kill_after, "controller"), 0) << read_file(dir + ".log");
  EXPECT_EQ(wait_exit(pid), 0) << read_file(dir + ".log");
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["window"], 32);
  const auto fo = events_of_kind(m, "failover");
  ASSERT_EQ(fo.size(), 1u) << m["events"].dump(1);
  EXPECT_EQ(read_file(dir + "/plant.state.csv"), read_file(ref + "/plant.state.csv"))
      << "killed after " << kill_after << " rows, failover at step " << fo[0]["step"];
  // The promoted instance's file: the steps it was active at, unmarked, without a gap.
  const std::string b = read_file(dir + "/controller_b.command.csv");
  std::vector<long> rows;  // the step column of every row
  std::istringstream lines(b);
  std::string line;
  std::getline(lines, line);  // the header
  while (std::getline(lines, line)) rows.push_back(std::stol(line.substr(0, line.find(','))));
  ASSERT_FALSE(rows.empty()) << b;
  EXPECT_EQ(rows.back(), 3999) << "to the last step";
  for (std::size_t i = 1; i < rows.size(); ++i) ASSERT_EQ(rows[i], rows[i - 1] + 1) << b;
}

TEST(Failover, AStalledControllerMissesTheStepDeadlineAndTheStandbyTakesOver) {
  // SIGSTOP keeps the process alive but stalled; with a 30 s lease (a frozen process is lost
  // after a lease) the step deadline comes first. The plant waits on it too, but the stall's
  // root is blamed, and the probe says its process is stopped.
  const std::vector<std::string> sets = {"duration=20s"};
  const std::string& ref = reference_run("cmg_failover", sets);
  const std::string dir = scratch_dir("stalled");
  const pid_t pid =
      start_cosim({"run", scenario("cmg_failover"), "--out", dir, "--quiet", "--set", sets[0],
                   "--set", "faults.lease=30s", "--set", "faults.step_deadline=2s"},
                  dir + ".log");
  const std::string run_id = wait_for_run_id(dir);
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 400)) << read_file(dir + ".log");
  const int victim = participant_pid(run_id, "controller");
  ASSERT_GT(victim, 0);
  ::kill(victim, SIGSTOP);
  EXPECT_EQ(wait_exit(pid), 0) << read_file(dir + ".log");
  ::kill(victim, SIGKILL);
  const auto m = read_manifest(dir);
  const auto fo = events_of_kind(m, "failover");
  ASSERT_EQ(fo.size(), 1u) << m["events"].dump(1);
  EXPECT_EQ(fo[0]["from"], "controller");
  EXPECT_NE(fo[0]["detail"].get<std::string>().find("missed the step deadline"), std::string::npos);
  // Who waits on whom depends on where in its step the stop caught the controller: before its
  // command (the plant waits on it), or after the command but before its done (then it is the
  // one missing, having read the sensor). The stopped process is named below either way.
  const std::string detail = fo[0]["detail"];
  EXPECT_TRUE(detail.find("it waits on the outputs of controller") != std::string::npos ||
              detail.find("has not reported it (it waits on the outputs of sensor)") !=
                  std::string::npos)
      << detail;
  // The one really stuck is named: the controller's process is stopped (the deadline came before
  // the 30 s lease, and the probe says so).
  EXPECT_NE(fo[0]["detail"].get<std::string>().find("'controller' (pid " + std::to_string(victim) +
                                                    ", host "),
            std::string::npos)
      << fo[0]["detail"];
  EXPECT_NE(fo[0]["detail"].get<std::string>().find("is stopped (state T)"), std::string::npos)
      << fo[0]["detail"];
  EXPECT_EQ(read_file(dir + "/plant.state.csv"), read_file(ref + "/plant.state.csv"));
}

TEST(Faults, PausePolicyWaitsForAReplacementUnderTheSameNameAndContinues) {
  const std::vector<std::string> sets = {"duration=40s"};
  const std::string& ref = reference_run("cmg_initial_state", sets);
  const std::string dir = scratch_dir("pause");
  const pid_t pid = start_cosim({"run", scenario("cmg_initial_state"), "--out", dir, "--quiet",
                                 "--set", sets[0], "--set", "controller.on_fault=pause"},
                                dir + ".log");
  const std::string run_id = wait_for_run_id(dir);
  ASSERT_GT(kill_participant_after(dir, 500, "controller"), 0) << read_file(dir + ".log");
  // The run waits: no step completes until a replacement joins (by hand, as an operator would).
  // The steps already in flight when the kill landed (up to a lookahead window of 8, whose
  // outputs the controller had published) complete first, within milliseconds; from then on
  // the recording does not grow.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto m_rows = rows_of(dir + "/plant.state.csv");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(rows_of(dir + "/plant.state.csv"), m_rows);
  const auto repl =
      run_command(bin_dir() + "/cmg_time_optimal --name controller --run " + run_id, 120);
  EXPECT_EQ(repl.exit_code, 0) << repl.output;
  EXPECT_EQ(wait_exit(pid), 0) << read_file(dir + ".log");
  const auto m = read_manifest(dir);
  ASSERT_EQ(events_of_kind(m, "paused").size(), 1u) << m["events"].dump(1);
  ASSERT_EQ(events_of_kind(m, "resumed").size(), 1u) << m["events"].dump(1);
  EXPECT_EQ(events_of_kind(m, "paused")[0]["step"], events_of_kind(m, "resumed")[0]["step"]);
  // The law is memoryless, so the replacement continues exactly where the lost one stopped.
  EXPECT_EQ(read_file(dir + "/plant.state.csv"), read_file(ref + "/plant.state.csv"));
}

TEST(Faults, Kill9OfThePlantAbortsNamingItKeepsEveryStepAndLeavesNoProcess) {
  const std::string dir = scratch_dir("plant_killed");
  const pid_t pid = start_cosim(
      {"run", scenario("cmg_failover"), "--out", dir, "--quiet", "--set", "duration=600s"},
      dir + ".log");
  const std::string run_id = wait_for_run_id(dir);
  const int victim = kill_participant_after(dir, 300, "plant");
  ASSERT_GT(victim, 0) << read_file(dir + ".log");
  EXPECT_NE(wait_exit(pid), 0) << read_file(dir + ".log");
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "aborted");
  const std::string failure = m["failure"];
  EXPECT_NE(failure.find("participant 'plant' (pid " + std::to_string(victim)), std::string::npos)
      << failure;
  EXPECT_NE(failure.find("host "), std::string::npos) << failure;
  EXPECT_NE(failure.find("at step " + std::to_string(m["steps"].get<long long>())),
            std::string::npos)
      << failure;
  EXPECT_NE(failure.find("killed by signal 9"), std::string::npos) << failure;
  EXPECT_GE(rows_of(dir + "/plant.state.csv"), m["steps"].get<std::size_t>() + 1);
  EXPECT_GE(rows_of(dir + "/controller.command.csv"), m["steps"].get<std::size_t>() + 1);
  EXPECT_TRUE(wait_gone(run_id, std::chrono::seconds(5)));
}

// The recorder flushes its files only before each done it reports (every 16 steps with the
// default window of 32), and the samples reach it in record batches: killed with SIGKILL, it
// still leaves every step that the run counted as completed on disk, in whole rows.
TEST(Faults, Kill9OfTheRecorderLeavesEveryCompletedStepOnDisk) {
  const std::string dir = scratch_dir("recorder_killed");
  const pid_t pid = start_cosim(
      {"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--set", "duration=600s"},
      dir + ".log");
  const std::string run_id = wait_for_run_id(dir);
  const int victim = kill_participant_after(dir, 1000, "recorder");
  ASSERT_GT(victim, 0) << read_file(dir + ".log");
  EXPECT_NE(wait_exit(pid), 0) << read_file(dir + ".log");
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "aborted");
  EXPECT_EQ(m["window"], 32);
  EXPECT_NE(m["failure"].get<std::string>().find("participant 'recorder'"), std::string::npos)
      << m["failure"];
  const auto completed = m["steps"].get<std::size_t>();
  EXPECT_GE(completed, 900u);
  for (const char* f : {"plant.state.csv", "plant.saturation.csv", "sensor.measurement.csv",
                        "sensor.draws.csv", "controller.command.csv"}) {
    SCOPED_TRACE(f);
    const std::string text = read_file(dir + "/" + f);
    EXPECT_GE(rows_of(dir + "/" + f), completed + 1) << "header and every completed step";
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n') << "no torn row";
  }
  EXPECT_TRUE(wait_gone(run_id, std::chrono::seconds(5)));
}

TEST(Faults, OrchestratorKilledMakesEveryHandStartedParticipantExitWithinItsLease) {
  // Participants started by hand (no --die-with-parent): only DDS liveliness tells them.
  const std::string dir = scratch_dir("orchestrator_killed");
  const std::string run_id = "it_orch_kill_" + std::to_string(::getpid());
  const pid_t orch = start_cosim({"orchestrate", scenario("cmg_initial_state"), "--quiet", "--out",
                                  dir, "--run", run_id, "--set", "duration=600s"},
                                 dir + ".log");
  std::vector<pid_t> parts;
  for (const auto& [name, exe] :
       std::vector<std::pair<std::string, std::string>>{{"plant", "cmg_plant"},
                                                        {"sensor", "cmg_sensor"},
                                                        {"controller", "cmg_time_optimal"},
                                                        {"recorder", "cosim_recorder"}}) {
    parts.push_back(start_background(bin_dir() + "/" + exe, {"--name", name, "--run", run_id},
                                     dir + "." + name + ".log"));
  }
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 300)) << read_file(dir + ".log");
  ::kill(orch, SIGKILL);
  wait_exit(orch);
  // The orchestrator's lease is 1 s; the bound is the lease + 2 s.
  const auto killed = std::chrono::steady_clock::now();
  std::vector<int> codes;
  for (pid_t p : parts) {
    int status = 0;
    while (waitpid(p, &status, WNOHANG) == 0 &&
           std::chrono::steady_clock::now() - killed < std::chrono::seconds(3))
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (waitpid(p, &status, WNOHANG) == 0 && kill(p, 0) == 0) {
      ADD_FAILURE() << "participant pid " << p << " still running 3 s after the orchestrator died";
      kill(p, SIGKILL);
      waitpid(p, &status, 0);
    }
  }
  EXPECT_NE(read_file(dir + ".plant.log").find("lost the orchestrator"), std::string::npos)
      << read_file(dir + ".plant.log");
  EXPECT_TRUE(processes_matching(run_id).empty());
}

TEST(Faults, CosimRunKilledTakesItsParticipantsWithIt) {
  const std::string dir = scratch_dir("cosim_killed");
  const pid_t pid = start_cosim(
      {"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--set", "duration=600s"},
      dir + ".log");
  const std::string run_id = wait_for_run_id(dir);
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 300));
  ::kill(pid, SIGKILL);
  wait_exit(pid);
  EXPECT_TRUE(wait_gone(run_id, std::chrono::seconds(3)));
}

TEST(Isolation, TwoConcurrentRunsWithDifferentSeedsEachEqualTheirRunAlone) {
  // Sensor noise seeded from the run's seed makes the seed matter.
  const std::vector<std::string> base = {"sensor.noise_std=2e-6", "duration=10s"};
  const std::string& alone1 = reference_run("cmg_initial_state", {base[0], base[1], "seed=1"});
  const std::string& alone2 = reference_run("cmg_initial_state", {base[0], base[1], "seed=2"});
  ASSERT_NE(read_file(alone1 + "/plant.state.csv"), read_file(alone2 + "/plant.state.csv"))
      << "the seed changes nothing: the test would prove nothing";
  const std::string d1 = scratch_dir("concurrent_1"), d2 = scratch_dir("concurrent_2");
  auto args = [&](const std::string& dir, const std::string& seed) {
    return std::vector<std::string>{"run",     scenario("cmg_initial_state"),
                                    "--out",   dir,
                                    "--quiet", "--set",
                                    base[0],   "--set",
                                    base[1],   "--set",
                                    seed};
  };
  const pid_t p1 = start_cosim(args(d1, "seed=1"), d1 + ".log");
  const pid_t p2 = start_cosim(args(d2, "seed=2"), d2 + ".log");
  EXPECT_EQ(wait_exit(p1), 0) << read_file(d1 + ".log");
  EXPECT_EQ(wait_exit(p2), 0) << read_file(d2 + ".log");
  for (const auto& f : {"plant.state.csv", "sensor.measurement.csv", "controller.command.csv"}) {
    EXPECT_EQ(read_file(d1 + "/" + f), read_file(alone1 + "/" + f)) << f;
    EXPECT_EQ(read_file(d2 + "/" + f), read_file(alone2 + "/" + f)) << f;
  }
}

TEST(Isolation, AStrayWriterOnTheRunsTopicIsIgnoredAndReported) {
  const std::vector<std::string> sets = {"duration=20s"};
  const std::string& ref = reference_run("cmg_initial_state", sets);
  const std::string dir = scratch_dir("stray");
  const pid_t pid =
      start_cosim({"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--set", sets[0]},
                  dir + ".log");
  const std::string run_id = wait_for_run_id(dir);
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 20)) << read_file(dir + ".log");
  // It writes every step's command, as 'rogue', on the controller's own topic.
  const auto stray = run_command(bin_dir() + "/cosim_stray_writer --run " + run_id +
                                 " --owner controller --port command --as rogue --steps 4000");
  EXPECT_EQ(stray.exit_code, 0) << stray.output;
  EXPECT_EQ(wait_exit(pid), 0) << read_file(dir + ".log");
  EXPECT_EQ(read_file(dir + "/plant.state.csv"), read_file(ref + "/plant.state.csv"));
  EXPECT_EQ(read_file(dir + "/controller.command.csv"), read_file(ref + "/controller.command.csv"));
  const auto m = read_manifest(dir);
  bool named = false;
  for (const auto& e : events_of_kind(m, "stray"))
    named = named || e["detail"].get<std::string>().find("'rogue'") != std::string::npos;
  EXPECT_TRUE(named) << m["events"].dump(1);
}
