// Truthful fault detection with real processes over real DDS (issue 17, items 4, 5 and 8): a
// frozen participant is named on both vendors, a short STOP/CONT is harmless, a stopped (but
// live) orchestrator is waited for, not given up, and a second process under a roster name in
// use is refused. The longer campaign (every role, both vendors, kill -9, STOP, STOP/CONT) is
// scripts/fault_campaign.sh; the load test is scripts/load_test.sh.
//
// Every process signalled here was started by this test (a `cosim run` and its children, or a
// participant started by hand); a guard kills and reaps them whatever happens.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "cosim/core/liveness.hpp"
#include "run_helpers.hpp"

using namespace cosim::testing;
using cosim::probe_process;
using cosim::ProcessState;

namespace {

// Kills (SIGCONT first, so a stopped one dies at once) and reaps the processes it holds.
struct Reaper {
  std::vector<pid_t> own;     // our children: reaped
  std::vector<pid_t> others;  // our grandchildren (a `cosim run`'s participants): killed only
  ~Reaper() {
    for (pid_t p : others)
      if (probe_process(p).state != ProcessState::gone) {
        ::kill(p, SIGCONT);
        ::kill(p, SIGKILL);
      }
    for (pid_t p : own) {
      ::kill(p, SIGCONT);
      ::kill(p, SIGKILL);
      waitpid(p, nullptr, 0);
    }
  }
};

pid_t start_cosim(const std::vector<std::string>& args, const std::string& log) {
  return start_background(bin_dir() + "/cosim", args, log);
}

int participant_pid(const std::string& run_id, const std::string& name) {
  const auto pids = processes_matching("--name " + name + " --run " + run_id);
  return pids.empty() ? -1 : pids.front();
}

std::size_t rows_of(const std::string& csv) {
  std::ifstream in(csv);
  return static_cast<std::size_t>(
      std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
}

bool wait_state(pid_t pid, ProcessState want) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    if (probe_process(pid).state == want) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

bool wait_gone(const std::string& run_id) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    if (processes_matching(run_id).empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

class FrozenParticipant : public ::testing::TestWithParam<std::string> {};

}  // namespace

// Under Fast DDS 2.9 a SIGSTOPped process never lapses (liveness.hpp says why): the probe
// names it, on either vendor, instead of the step deadline blaming the plant.
TEST_P(FrozenParticipant, SigstopOfTheControllerAbortsNamingItAsFrozen) {
  const std::string dds = GetParam();
  const std::string dir = scratch_dir("frozen_" + dds);
  Reaper reaper;
  const pid_t pid = start_cosim({"run", scenario("cmg_initial_state"), "--dds", dds, "--out", dir,
                                 "--quiet", "--set", "duration=600s"},
                                dir + ".log");
  reaper.own.push_back(pid);
  const std::string run_id = wait_for_run_id(dir);
  ASSERT_FALSE(run_id.empty()) << read_file(dir + ".log");
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 300)) << read_file(dir + ".log");
  const int victim = participant_pid(run_id, "controller");
  ASSERT_GT(victim, 0);
  reaper.others.push_back(victim);
  ::kill(victim, SIGSTOP);
  EXPECT_EQ(wait_exit(pid), 1) << read_file(dir + ".log");
  reaper.own.clear();
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "aborted");
  const std::string failure = m["failure"];
  const std::string steps = std::to_string(m["steps"].get<long long>());
  EXPECT_NE(failure.find("participant 'controller' (pid " + std::to_string(victim)),
            std::string::npos)
      << failure;
  EXPECT_NE(failure.find("lost at step " + steps + ": its process is frozen: stopped (state T"),
            std::string::npos)
      << failure;
  EXPECT_EQ(failure.find("plant"), std::string::npos) << failure;
  EXPECT_GE(rows_of(dir + "/plant.state.csv"), m["steps"].get<std::size_t>() + 1);
  EXPECT_TRUE(wait_gone(run_id));
}

INSTANTIATE_TEST_SUITE_P(BothVendors, FrozenParticipant, ::testing::Values("fast", "cyclone"));

TEST(FaultDetection, StopAndContWithinTheLeaseIsHarmless) {
  // A 30 s lease leaves the test all the time it needs between STOP and CONT.
  const std::string dir = scratch_dir("stop_cont");
  Reaper reaper;
  const pid_t pid = start_cosim(
      {"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--set", "duration=20s",
       "--set", "faults.lease=30s", "--set", "faults.step_deadline=60s"},
      dir + ".log");
  reaper.own.push_back(pid);
  const std::string run_id = wait_for_run_id(dir);
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 300)) << read_file(dir + ".log");
  const int victim = participant_pid(run_id, "controller");
  ASSERT_GT(victim, 0);
  reaper.others.push_back(victim);
  ::kill(victim, SIGSTOP);
  ASSERT_TRUE(wait_state(victim, ProcessState::stopped));
  const std::size_t rows_stopped = rows_of(dir + "/plant.state.csv");
  ::kill(victim, SIGCONT);
  EXPECT_EQ(wait_exit(pid), 0) << read_file(dir + ".log");
  reaper.own.clear();
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_TRUE(events_of_kind(m, "fault").empty()) << m["events"].dump(1);
  EXPECT_GT(m["steps"].get<std::size_t>(), rows_stopped);
}

// Item 4: the participants' watch of the orchestrator lapses (its lease is 1 s, it is stopped
// for 3), but its process is there: they wait for it, and the run completes. Before, each
// exited "lost the orchestrator (liveliness)" and the manifest blamed one of them.
TEST(FaultDetection, AStoppedOrchestratorIsWaitedForNotGivenUp) {
  const std::string dir = scratch_dir("orchestrator_stopped");
  Reaper reaper;
  const pid_t pid = start_cosim(
      {"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--set", "duration=20s"},
      dir + ".log");
  reaper.own.push_back(pid);
  ASSERT_FALSE(wait_for_run_id(dir).empty());
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 300)) << read_file(dir + ".log");
  ::kill(pid, SIGSTOP);
  ASSERT_TRUE(wait_state(pid, ProcessState::stopped));
  std::this_thread::sleep_for(std::chrono::seconds(3));  // the fault: three leases long
  ::kill(pid, SIGCONT);
  EXPECT_EQ(wait_exit(pid), 0) << read_file(dir + ".log");
  reaper.own.clear();
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "completed") << m.dump(1);
  EXPECT_TRUE(events_of_kind(m, "fault").empty()) << m["events"].dump(1);
  // Cyclone reports the lapse; it is in the record as an event, not as a loss.
  std::size_t lapses = 0;
  for (const auto& e : m["events"])
    if (e["kind"].get<std::string>().find("liveliness") != std::string::npos) ++lapses;
  EXPECT_GT(lapses, 0u) << m["events"].dump(1);
  for (const auto& p : m["participants"]) EXPECT_EQ(p["exit_code"], 0) << p.dump();
}

// Item 8: a hand-started `cmg_time_optimal --name controller` while the launched controller
// runs is refused with one line and exit 5; the manifest keeps the launched one's pid.
TEST(FaultDetection, ASecondProcessUnderARosterNameInUseIsRefused) {
  const std::string dir = scratch_dir("name_taken");
  Reaper reaper;
  const pid_t pid = start_cosim(
      {"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--set", "duration=600s"},
      dir + ".log");
  reaper.own.push_back(pid);
  const std::string run_id = wait_for_run_id(dir);
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 300)) << read_file(dir + ".log");
  const int launched = participant_pid(run_id, "controller");
  ASSERT_GT(launched, 0);
  const auto intruder =
      run_command(bin_dir() + "/cmg_time_optimal --name controller --run " + run_id, 60);
  EXPECT_EQ(intruder.exit_code, 5) << intruder.output;
  const auto lines = lines_of(intruder.output);
  ASSERT_EQ(lines.size(), 1u) << intruder.output;
  EXPECT_EQ(lines[0], "controller: refused: the name 'controller' in run '" + run_id +
                          "' is held by pid " + std::to_string(launched) + " on host " +
                          cosim::this_host_name() + "; exiting");
  // The run goes on undisturbed; end it.
  const std::size_t rows = rows_of(dir + "/plant.state.csv");
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", rows + 100));
  ::kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130) << read_file(dir + ".log");
  reaper.own.clear();
  const auto m = read_manifest(dir);
  // Interrupted inside a window: what is on disk is told, the plant's state CSV holding that
  // many rows (the header aside), at least the steps everyone reported done.
  ASSERT_TRUE(m.contains("steps_recorded")) << m.dump(1);
  EXPECT_EQ(m["steps_recorded"].get<std::size_t>(), rows_of(dir + "/plant.state.csv") - 1);
  EXPECT_GE(m["steps_recorded"].get<long long>(), m["steps"].get<long long>());
  const auto taken = events_of_kind(m, "name_taken");
  ASSERT_EQ(taken.size(), 1u) << m["events"].dump(1);
  EXPECT_EQ(taken[0]["participant"], "controller");
  EXPECT_NE(taken[0]["detail"].get<std::string>().find("held by pid " + std::to_string(launched)),
            std::string::npos);
  for (const auto& p : m["participants"]) {
    if (p["name"] != "controller") continue;
    EXPECT_EQ(p["pid"], launched) << p.dump();
  }
  EXPECT_TRUE(wait_gone(run_id));
}
