// `cosim kill RUN --participant NAME` (issue 16, operator safety) with real processes: it
// refuses a listed pid whose command line is not that run's participant, does not match a run
// id that merely starts with the one asked for (what `pgrep -f "--run ID"` did), and kills the
// right participant of a live failover run, which completes with a failover event.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace cosim::testing;

namespace {

// Alive and not a zombie (our own children are reaped only by wait_exit).
bool alive(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] != 'Z';
}

// A process of this test (sh waiting on sleep), with `words` on its command line.
pid_t start_decoy(const std::vector<std::string>& words, const std::string& log) {
  std::vector<std::string> args = {"-c", "sleep 300; :", "sh"};
  args.insert(args.end(), words.begin(), words.end());
  return start_background("/bin/sh", args, log);
}

void stop(pid_t pid) {
  ::kill(pid, SIGKILL);
  wait_exit(pid);
}

}  // namespace

TEST(CosimKill, RefusesAListedPidWhoseCommandLineLacksTheRunId) {
  const std::string dir = scratch_dir("kill_refuse");
  fs::create_directories(dir);
  const pid_t decoy = start_decoy({"--name", "controller"}, dir + ".decoy.log");
  std::ofstream(dir + "/run.json")
      << nlohmann::json{{"run_id", "cmg_fake_1"},
                        {"participants", {{{"name", "controller"}, {"pid", decoy}}}}}
             .dump();
  const auto r = run_cosim({"kill", dir, "--participant", "controller", "--signal", "KILL"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("error: refused: pid " + std::to_string(decoy) +
                          " (listed for 'controller' in " + dir + ")"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("lacks --name controller --run cmg_fake_1; nothing signalled"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(alive(decoy));
  stop(decoy);
}

TEST(CosimKill, ANameNotInTheRunAndAnInProcessRunAreRefusedWithoutLookingForProcesses) {
  const std::string dir = scratch_dir("kill_names");
  auto r = run_cosim({"run", scenario("cmg_step"), "--inproc", "--quiet", "--set", "duration=0.05s",
                      "--out", dir});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Its files list the orchestrator's pid for every participant: threads, not processes.
  r = run_cosim({"kill", dir, "--participant", "plant"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is an in-process run (cosim run --inproc)"), std::string::npos)
      << r.output;
  const std::string procs = scratch_dir("kill_names_processes");
  r = run_cosim(
      {"run", scenario("cmg_step"), "--quiet", "--set", "duration=0.05s", "--out", procs});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_cosim({"kill", procs, "--participant", "nosuch"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(
      r.output.find("error: 'nosuch' is not a participant of this run (participants: plant, "),
      std::string::npos)
      << r.output;
}

TEST(CosimKill, ARunIdMatchesOnlyAsAWholeWord) {
  // A participant of run cmg_fake_12 is not one of run cmg_fake_1 (`pgrep -f "--run
  // cmg_fake_1"` matched it), and an empty or patterned id is refused before any lookup.
  const std::string dir = scratch_dir("kill_words");
  const pid_t other = start_decoy({"--name", "controller", "--run", "cmg_fake_12"}, dir + ".log");
  auto r = run_cosim({"kill", "cmg_fake_1", "--participant", "controller", "--signal", "KILL"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("error: no process of participant 'controller' in run 'cmg_fake_1' is "
                          "running"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(alive(other));
  r = run_cosim({"kill", "cmg_fake_*", "--participant", "controller"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(alive(other));
  r = run_cosim({"kill", "cmg_fake_12", "--participant", "controller", "--signal", "warp"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --signal warp: not a signal"), std::string::npos) << r.output;
  EXPECT_TRUE(alive(other));
  // The whole id finds it, and the signal reaches exactly it.
  r = run_cosim({"kill", "cmg_fake_12", "--participant", "controller", "--signal", "KILL"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("sent SIGKILL to participant 'controller' of run 'cmg_fake_12' (pid " +
                          std::to_string(other)),
            std::string::npos)
      << r.output;
  EXPECT_EQ(wait_exit(other), 128 + SIGKILL);
}

TEST(CosimKill, KillsTheActiveControllerOfALiveFailoverRun) {
  const std::string dir = scratch_dir("kill_failover");
  const pid_t run = start_background(
      bin_dir() + "/cosim",
      {"run", scenario("cmg_failover"), "--quiet", "--set", "duration=120s", "--out", dir},
      dir + ".log");
  const std::string run_id = wait_for_run_id(dir);
  ASSERT_FALSE(run_id.empty());
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 300));
  const auto listed = nlohmann::json::parse(read_file(dir + "/run.json"));
  int controller_pid = -1, standby_pid = -1;
  for (const auto& p : listed["participants"]) {
    if (p["name"] == "controller") controller_pid = p["pid"].get<int>();
    if (p["name"] == "controller_b") standby_pid = p["pid"].get<int>();
  }
  ASSERT_GT(controller_pid, 0) << listed.dump(2);
  const auto r = run_cosim({"kill", dir, "--participant", "controller", "--signal", "KILL"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("sent SIGKILL to participant 'controller' of run '" + run_id + "' (pid " +
                          std::to_string(controller_pid)),
            std::string::npos)
      << r.output;
  ASSERT_EQ(wait_exit(run), 0) << read_file(dir + ".log");
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  int failovers = 0;
  for (const auto& e : m["events"])
    if (e["kind"] == "failover") {
      ++failovers;
      EXPECT_EQ(e["from"], "controller");
      EXPECT_EQ(e["to"], "controller_b");
    }
  EXPECT_EQ(failovers, 1) << m["events"].dump(2);
  for (const auto& p : m["participants"]) {
    if (p["name"] == "controller") {
      EXPECT_EQ(p["exit_code"], 128 + SIGKILL);
    }
    if (p["name"] == "controller_b") {
      EXPECT_EQ(p["pid"], standby_pid);
      EXPECT_EQ(p["exit_code"], 0);
    }
  }
  // The console summary names the failover.
  const std::string summary = read_file(dir + ".log");
  EXPECT_NE(summary.find("failover     step "), std::string::npos) << summary;
  EXPECT_NE(summary.find(": controller -> controller_b (controller lost)"), std::string::npos)
      << summary;
}
