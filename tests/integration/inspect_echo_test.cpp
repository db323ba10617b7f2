// `cosim inspect` and `cosim echo` (issue 15) on a live 60 s run: real processes, read-only.
// Inspect lists the run's participants, signals and progress; echo prints samples as they are
// published, and every row it printed is byte for byte the row the recorder wrote for that step.
// Both are only readers, so the run they looked at keeps the bytes of a run nobody looked at.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <regex>

#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace cosim::testing;

namespace {

// A paced 60 s CMG run in the background (real time: 12,000 steps of 5 ms), on `dds`.
pid_t start_live_run(const std::string& dir, const std::string& dds) {
  return start_background(bin_dir() + "/cosim",
                          {"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--dds",
                           dds, "--pace", "1", "--set", "duration=60s"},
                          dir + ".log");
}

// Ends our own run (SIGINT: it stops at a step boundary, keeping every completed step).
void stop_run(pid_t pid) {
  ::kill(pid, SIGINT);
  wait_exit(pid);
}

std::map<long long, std::string> rows_by_step(const std::string& csv_text) {
  std::map<long long, std::string> rows;
  const auto lines = lines_of(csv_text);
  for (std::size_t i = 1; i < lines.size(); ++i) rows[std::stoll(lines[i])] = lines[i];
  return rows;
}

class LiveRunLook : public ::testing::TestWithParam<std::string> {};

TEST_P(LiveRunLook, InspectListsItAndEchoPrintsTheRecordersRows) {
  const std::string dds = GetParam();
  const std::string dir = scratch_dir("inspect_echo_" + dds);
  const pid_t run = start_live_run(dir, dds);
  ASSERT_FALSE(wait_for_run_id(dir).empty()) << read_file(dir + ".log");
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 20)) << read_file(dir + ".log");

  const auto inspect = run_cosim({"inspect", dir, "--watch", "1s"}, 60);
  EXPECT_EQ(inspect.exit_code, 0) << inspect.output;
  const auto& out = inspect.output;
  for (const std::string name : {"plant", "sensor", "controller", "recorder"}) {
    const std::regex row("\n  " + name + " +" + name + " +active +ready +\\S+ +" + dds +
                         " +[0-9]+ +\\S+\n");
    EXPECT_TRUE(std::regex_search(out, row)) << name << " not listed as active and ready:\n" << out;
  }
  for (const std::string sig :
       {"plant.state +CmgState", "plant.saturation +CmgSaturationFlags",
        "sensor.measurement +CmgMeasurement", "controller.command +CmgCommand"}) {
    // A paced run publishes every signal about 200 times a second: more than none.
    const std::regex row("\n  " + sig + " +([0-9]+) +([0-9]+)\n");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(out, m, row)) << sig << ":\n" << out;
    EXPECT_GT(std::stoll(m[1]), 0) << sig << ":\n" << out;
    EXPECT_GT(std::stoll(m[2]), 0) << sig << ":\n" << out;
  }
  std::smatch step;
  ASSERT_TRUE(std::regex_search(out, step, std::regex("\nstep ([0-9]+) of 12000 \\(t = "))) << out;
  EXPECT_GT(std::stoll(step[1]), 0);

  const auto state = run_cosim({"echo", dir, "plant.state", "--count", "50"}, 60);
  const auto command = run_cosim({"echo", dir, "controller.command", "--for", "1s"}, 60);
  stop_run(run);
  ASSERT_EQ(state.exit_code, 0) << state.output;
  ASSERT_EQ(command.exit_code, 0) << command.output;

  for (const auto& [echoed, csv] : {std::pair{state.output, dir + "/plant.state.csv"},
                                    std::pair{command.output, dir + "/controller.command.csv"}}) {
    const std::string recorded = read_file(csv);
    const auto echoed_lines = lines_of(echoed);
    ASSERT_GT(echoed_lines.size(), 1u) << echoed;
    EXPECT_EQ(echoed_lines[0], lines_of(recorded)[0]) << "the header is the CSV's";
    const auto recorded_rows = rows_by_step(recorded);
    for (const auto& [k, row] : rows_by_step(echoed)) {
      const auto it = recorded_rows.find(k);
      if (it == recorded_rows.end()) continue;  // after the step the interrupted run stopped at
      EXPECT_EQ(row, it->second) << csv << " step " << k;
    }
  }
  EXPECT_EQ(lines_of(state.output).size(), 51u) << "header and --count rows";
}

INSTANTIATE_TEST_SUITE_P(Vendors, LiveRunLook, ::testing::Values("cyclone", "fast"));

TEST(LiveRunLook, BadTargetsAreRefusedWithOneLine) {
  auto r = run_cosim({"inspect", "/nonexistent/run"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "error: /nonexistent/run: no such run directory\n");
  r = run_cosim({"echo", "cmg_*", "plant.state"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: "), std::string::npos) << r.output;
  r = run_cosim({"echo", "some_run", "plant"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "error: SIGNAL must be PARTICIPANT.PORT, got 'plant'\n");
  r = run_cosim({"inspect", "no_such_run_here_1", "--timeout", "1"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.output,
            "error: no run 'no_such_run_here_1' on DDS domain 0 (cyclone) answered within 1 s\n");
}

TEST(LiveRunLook, EchoNamesTheOutputsOfAParticipantWithoutThePort) {
  const std::string dir = scratch_dir("echo_bad_port");
  const pid_t run = start_live_run(dir, "cyclone");
  ASSERT_FALSE(wait_for_run_id(dir).empty()) << read_file(dir + ".log");
  const auto r = run_cosim({"echo", dir, "plant.torque"}, 60);
  const auto s = run_cosim({"echo", dir, "nobody.state"}, 60);
  stop_run(run);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output,
            "error: participant 'plant' has no output 'torque' (outputs: plant.state, "
            "plant.saturation)\n");
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.output.find("has no participant 'nobody'"), std::string::npos) << s.output;
}

}  // namespace
