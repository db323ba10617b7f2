// Run isolation and durable run directories (issue 17, defects 1-3), with real processes:
// run ids that are not ids, a second orchestrator for a live run id, two runs on one run
// directory, and a full disk (a small tmpfs mounted by the test).
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "cosim/core/csv_signal_file.hpp"
#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace cosim::testing;

namespace {

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// Every CSV in `dir` is whole: empty, or a header and complete rows, the last ending in '\n'.
void expect_whole_csvs(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".csv") continue;
    const std::string text = read_file(e.path());
    if (text.empty()) continue;
    EXPECT_EQ(text.back(), '\n') << e.path() << " ends in a torn row";
    EXPECT_NO_THROW(cosim::read_csv_table(e.path())) << e.path();
  }
}

}  // namespace

TEST(RunIdIsolation, PatternsAndOverlongIdsAreRefusedAtEveryEntryPointWithOneLine) {
  const std::string dir = scratch_dir("bad_run_ids");
  const std::vector<std::string> ids = {"*", "cmg_swap_*", "run?", "[ab]", std::string(65, 'a')};
  for (const auto& id : ids) {
    const auto orch = run_cosim({"orchestrate", scenario("cmg_initial_state"), "--run", id, "--out",
                                 dir, "--join-timeout", "3", "--quiet"});
    EXPECT_EQ(orch.exit_code, 2) << orch.output;
    EXPECT_EQ(lines_of(orch.output).size(), 1u) << orch.output;
    EXPECT_EQ(orch.output.rfind("error: run id '" + id + "' ", 0), 0u) << orch.output;
    EXPECT_FALSE(fs::exists(dir)) << "refused before touching the run directory";

    const auto plant = run_command(bin_dir() + "/cmg_plant --name plant --run '" + id + "'", 30);
    EXPECT_EQ(plant.exit_code, 2) << plant.output;
    EXPECT_EQ(lines_of(plant.output).size(), 1u) << plant.output;
    EXPECT_EQ(plant.output.rfind("error: run id '" + id + "' ", 0), 0u) << plant.output;

    const auto swap = run_cosim({"swap", id, "--to", "controller_b", "--timeout", "3"});
    EXPECT_EQ(swap.exit_code, 2) << swap.output;
    EXPECT_EQ(lines_of(swap.output).size(), 1u) << swap.output;
    EXPECT_EQ(swap.output.rfind("error: run id '" + id + "' ", 0), 0u) << swap.output;
  }
}

TEST(RunIdIsolation, ASecondOrchestratorForALiveRunIdIsRefusedAndTheLiveRunGoesOnUnharmed) {
  // The victim's orchestrator uses Fast DDS; the intruders ask with both vendors.
  const std::string victim_dir = scratch_dir("live_victim");
  const pid_t victim =
      start_background(bin_dir() + "/cosim",
                       {"run", scenario("cmg_swap"), "--out", victim_dir, "--dds", "fast",
                        "--quiet", "--set", "duration=600s", "--set", "swaps=[]"},
                       victim_dir + ".log");
  const std::string run_id = wait_for_run_id(victim_dir);
  ASSERT_FALSE(run_id.empty()) << read_file(victim_dir + ".log");
  ASSERT_TRUE(wait_for_lines(victim_dir + "/plant.state.csv", 50))
      << read_file(victim_dir + ".log");

  for (const std::string dds : {"cyclone", "fast"}) {
    const std::string dir = scratch_dir("intruder_" + dds);
    const auto r = run_cosim({"orchestrate", scenario("cmg_swap"), "--run", run_id, "--dds", dds,
                              "--out", dir, "--join-timeout", "3", "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(lines_of(r.output).size(), 1u) << r.output;
    EXPECT_EQ(first_line(r.output).rfind("error: run id '" + run_id +
                                             "' is already in use by a live orchestrator (pid " +
                                             std::to_string(victim) + " on host ",
                                         0),
              0u)
        << r.output;
  }
  // The wildcard intruder and a swap addressed to every cmg_swap run.
  const auto wild = run_cosim({"orchestrate", scenario("cmg_swap"), "--run", "*", "--out",
                               scratch_dir("intruder_wild"), "--join-timeout", "3", "--quiet"});
  EXPECT_EQ(wild.exit_code, 2) << wild.output;
  const auto pattern = run_cosim({"swap", "cmg_swap_*", "--to", "controller_b", "--timeout", "3"});
  EXPECT_EQ(pattern.exit_code, 2) << pattern.output;
  // The run's own swap, by its directory, reaches exactly this run.
  const auto own = run_cosim({"swap", victim_dir, "--to", "controller_b"});
  EXPECT_EQ(own.exit_code, 0) << own.output;

  // Still stepping after all that, then ended by Ctrl-C: nothing else ended it.
  const std::size_t rows = lines_of(read_file(victim_dir + "/plant.state.csv")).size();
  EXPECT_TRUE(wait_for_lines(victim_dir + "/plant.state.csv", rows + 50));
  ::kill(victim, SIGINT);
  EXPECT_EQ(wait_exit(victim), 130) << read_file(victim_dir + ".log");
  const auto m = read_manifest(victim_dir);
  EXPECT_EQ(m["failure"], "interrupted by signal 2") << m.dump(2);
  EXPECT_TRUE(events_of_kind(m, "stray").empty()) << m.dump(2);
  const auto swaps = events_of_kind(m, "swap");
  ASSERT_EQ(swaps.size(), 1u) << m.dump(2);
  EXPECT_EQ(swaps[0]["mode"], "requested");
  expect_whole_csvs(victim_dir);
}

TEST(RunDirectoryIsolation, ASecondRunIntoALiveRunsDirectoryIsRefusedNamingThatRun) {
  const std::string dir = scratch_dir("shared_dir");
  const pid_t first = start_background(
      bin_dir() + "/cosim",
      {"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--set", "duration=600s"},
      dir + ".log");
  const std::string run_id = wait_for_run_id(dir);
  ASSERT_FALSE(run_id.empty()) << read_file(dir + ".log");
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 20)) << read_file(dir + ".log");

  const auto second = run_cosim({"run", scenario("cmg_step"), "--out", dir, "--quiet"});
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_EQ(lines_of(second.output).size(), 1u) << second.output;
  EXPECT_EQ(second.output.rfind("error: run directory " + dir + " is in use by run '" + run_id +
                                    "' (pid " + std::to_string(first) + " on host ",
                                0),
            0u)
      << second.output;

  ::kill(first, SIGINT);
  EXPECT_EQ(wait_exit(first), 130) << read_file(dir + ".log");
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["scenario"], "cmg_initial_state");
  EXPECT_EQ(m["run_id"], run_id);
  // Only the first run's files: cmg_step's disturbance never got a CSV here.
  EXPECT_FALSE(fs::exists(dir + "/disturbance.torque.csv"));
  expect_whole_csvs(dir);
  const auto state = cosim::read_csv_table(dir + "/plant.state.csv");
  for (std::size_t i = 0; i < state.rows.size(); ++i)
    ASSERT_EQ(state.rows[i][0], static_cast<double>(i)) << "row " << i;
}

TEST(RunDirectoryIsolation, TwoRunsWithTheDefaultOutStartedTogetherEachGetTheirOwnDirectory) {
  // The default name has one-second resolution; started together, the two runs most often
  // share that second (the RunDirectory unit test covers the same-second names deterministically).
  const std::string cwd = scratch_dir("default_out");
  fs::create_directories(cwd);
  std::vector<pid_t> runs;
  for (const char* log : {"/a.log", "/b.log"})
    runs.push_back(start_background(bin_dir() + "/cosim", {"run", scenario("cmg_step"), "--quiet"},
                                    cwd + log, cwd));
  for (const pid_t p : runs) EXPECT_EQ(wait_exit(p), 0) << read_file(cwd + "/a.log");
  std::vector<std::string> dirs;
  for (const auto& e : fs::directory_iterator(cwd + "/runs")) dirs.push_back(e.path());
  ASSERT_EQ(dirs.size(), 2u);
  EXPECT_NE(read_manifest(dirs[0])["run_id"], read_manifest(dirs[1])["run_id"]);
  for (const auto& d : dirs) {
    EXPECT_EQ(read_manifest(d)["status"], "completed") << d;
    EXPECT_EQ(lines_of(read_file(d + "/plant.state.csv")).size(), 381u) << d;
    expect_whole_csvs(d);
  }
}

TEST(RunDirectoryIsolation, ReusingAFinishedRunsDirectoryClearsItsFilesAndOnlyThose) {
  const std::string dir = scratch_dir("reused");
  ASSERT_EQ(run_cosim({"run", scenario("cmg_step"), "--out", dir, "--quiet"}).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir + "/controller.command.csv"));
  std::ofstream(dir + "/notes.txt") << "not cosim's\n";

  const auto r = run_cosim({"run", scenario("cmg_step"), "--out", dir, "--quiet", "--set",
                            "recorder.record=[plant.state]", "--set", "duration=1s"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_manifest(dir)["steps"], 200);
  EXPECT_EQ(lines_of(read_file(dir + "/plant.state.csv")).size(), 201u);
  for (const char* old : {"/controller.command.csv", "/sensor.measurement.csv",
                          "/disturbance.torque.csv", "/plant.saturation.csv"})
    EXPECT_FALSE(fs::exists(dir + old)) << old << " of the previous run is still there";
  EXPECT_EQ(read_file(dir + "/notes.txt"), "not cosim's\n");
  EXPECT_TRUE(fs::exists(dir + "/logs/plant.log"));

  // A directory with a manifest but no list of its files is not guessed at.
  const std::string foreign = scratch_dir("foreign");
  fs::create_directories(foreign);
  std::ofstream(foreign + "/manifest.json") << "{}\n";
  const auto refused = run_cosim({"run", scenario("cmg_step"), "--out", foreign, "--quiet"});
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_EQ(lines_of(refused.output).size(), 1u) << refused.output;
  EXPECT_EQ(read_file(foreign + "/manifest.json"), "{}\n");
}

// A tmpfs of a given size mounted on a fresh directory, unmounted when the test ends (also when
// it fails). Needs CAP_SYS_ADMIN; without it the test is skipped.
class SmallDisk {
 public:
  SmallDisk(const std::string& name, const std::string& size) : dir_(scratch_dir(name)) {
    fs::create_directories(dir_);
    const std::string source = "cosim_it_" + std::to_string(::getpid()) + "_" + name;
    const std::string options = "size=" + size + ",mode=0755";
    if (::mount(source.c_str(), dir_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) == 0)
      mounted_ = true;
    else
      error_ = std::strerror(errno);
  }
  ~SmallDisk() {
    if (mounted_ && ::umount2(dir_.c_str(), 0) != 0) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  bool mounted_ = false;
  std::string error_;
};

// flush_every 1 (the default: the disk fills mid-run) and larger than the run (every row is
// written by the last step, where the old recorder lost the error and the run "completed").
class DiskFull : public ::testing::TestWithParam<int> {};

TEST_P(DiskFull, AFullDiskEndsTheRunAbortedWithExit5AWholeManifestAndNoTornRow) {
  SmallDisk disk("disk_full_" + std::to_string(GetParam()), "232k");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here: " << disk.error();
  const std::string dir = disk.dir() + "/run";
  const auto r = run_cosim({"run", scenario("cmg_step"), "--out", dir, "--quiet", "--set",
                            "recorder.flush_every=" + std::to_string(GetParam())});
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  const auto m = read_manifest(dir);  // whole JSON, or this throws
  EXPECT_EQ(m["status"], "aborted");
  EXPECT_NE(m["failure"].get<std::string>().find("No space left on device"), std::string::npos)
      << m["failure"];
  EXPECT_FALSE(events_of_kind(m, "write_failed").empty()) << m.dump(2);
  EXPECT_LT(m["steps"].get<int>(), 380);
  EXPECT_FALSE(fs::exists(dir + "/manifest.json.tmp"));
  expect_whole_csvs(dir);
  EXPECT_TRUE(processes_matching(m["run_id"].get<std::string>()).empty());
}

INSTANTIATE_TEST_SUITE_P(FlushEvery, DiskFull, ::testing::Values(1, 100000));

TEST(DiskFullAtStart, ADiskWithNoRoomForTheManifestRunsNothingAndSaysSo) {
  SmallDisk disk("disk_tiny", "16k");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here: " << disk.error();
  const std::string dir = disk.dir() + "/run";
  const auto r = run_cosim({"run", scenario("cmg_step"), "--out", dir, "--quiet"});
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_EQ(lines_of(r.output).size(), 1u) << r.output;
  EXPECT_NE(r.output.find("manifest.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/manifest.json"));
  EXPECT_FALSE(fs::exists(dir + "/manifest.json.tmp"));
  EXPECT_FALSE(fs::exists(dir + "/run.json")) << "nothing was started";
}
