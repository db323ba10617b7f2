// cosim sweep through real, concurrent co-simulations: a grid crossed with seeds, each point an
// isolated run (its own run id); results.csv with the contract columns; resumable; a failed
// run is a row, not the end of the sweep; bad input refused before anything runs; --plot; and
// --bisect on the tendon arm's delay boundary.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "run_helpers.hpp"

using namespace cosim::testing;
namespace fs = std::filesystem;

namespace {

// results.csv as text rows of cells (it holds names and statuses, not only numbers).
std::vector<std::vector<std::string>> csv_rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& line : lines_of(read_file(path))) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

int column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

CommandResult sweep(const std::vector<std::string>& args) {
  std::vector<std::string> a = {"sweep"};
  a.insert(a.end(), args.begin(), args.end());
  return run_cosim(a, 600);
}

}  // namespace

TEST(Sweep, AGridTimesSeedsIsOneIsolatedRunEachResumableWithAPlot) {
  const std::string dir = scratch_dir("sweep_grid");
  const std::vector<std::string> args = {scenario("cmg_jitter"),
                                         "--grid",
                                         "sensor.jitter.mean=2ms,6ms",
                                         "--seeds",
                                         "2",
                                         "--set",
                                         "duration=1s",
                                         "--jobs",
                                         "2",
                                         "--out",
                                         dir,
                                         "--plot",
                                         "metrics.settle_time_s:sensor.jitter.mean"};
  const auto r = sweep(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("[sweep] 4/4 runs done, 0 failed"), std::string::npos) << r.output;
  const auto t = csv_rows(dir + "/results.csv");
  ASSERT_EQ(t.size(), 5u);
  for (const char* c : {"run", "status", "sensor.jitter.mean", "seed", "metrics.settle_time_s",
                        "steps_per_s", "wall_s"})
    EXPECT_GE(column(t[0], c), 0) << c;
  std::set<std::string> run_ids, draws;
  for (const auto& entry : fs::directory_iterator(dir + "/runs")) {
    if (!entry.is_directory()) continue;
    const auto m = read_manifest(entry.path().string());
    EXPECT_EQ(m["status"], "completed") << entry.path();
    run_ids.insert(m["run_id"].get<std::string>());
    draws.insert(read_file(entry.path().string() + "/sensor.draws.csv"));
  }
  EXPECT_EQ(run_ids.size(), 4u);  // four runs, four partitions
  EXPECT_EQ(draws.size(), 4u);    // every (mean, seed) its own realisation
  EXPECT_TRUE(fs::exists(dir + "/metrics.settle_time_s_vs_sensor.jitter.mean.png"));
  // The same command again runs nothing; a run whose manifest is gone runs again.
  const std::string before = read_file(dir + "/results.csv");
  const auto again = sweep(args);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("4 already done before this sweep"), std::string::npos);
  EXPECT_EQ(read_file(dir + "/results.csv"), before);
  fs::remove(dir + "/runs/sensor.jitter.mean=6ms__seed=2/manifest.json");
  const auto third = sweep(args);
  EXPECT_NE(third.output.find("3 already done before this sweep"), std::string::npos)
      << third.output;
}

TEST(Sweep, AFailedRunIsARowWithItsFailureAndTheSweepGoesOn) {
  const std::string dir = scratch_dir("sweep_failed");
  // phi = 1.6 rad is past the tendon arm's singular angle: the plant's set-up refuses it, so the
  // point's run starts nothing (issue 15) and its row says so.
  const auto r = sweep({scenario("tendon_delay"), "--grid", "plant.initial_state.phi=0.0,1.6",
                        "--set", "duration=0.2s", "--out", dir, "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  ASSERT_EQ(csv_rows(dir + "/results.csv").size(), 3u);
  const std::string csv = read_file(dir + "/results.csv");
  EXPECT_NE(csv.find(",completed,0.0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",failed,1.6,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("outside its domain"), std::string::npos) << csv;
}

TEST(Sweep, AResumeRunsAgainWhatChangedAndTwoSweepsNeverShareADirectory) {
  const std::string dir = scratch_dir("sweep_resume_changed");
  const std::vector<std::string> grid = {scenario("cmg_initial_state"), "--grid",
                                         "sensor.delay=0ms", "--out", dir};
  auto with = [&](const std::string& duration) {
    auto a = grid;
    a.insert(a.end(), {"--set", "duration=" + duration});
    return sweep(a);
  };
  ASSERT_EQ(with("0.1s").exit_code, 0);
  const std::string run = dir + "/runs/sensor.delay=0ms__seed=1";
  EXPECT_EQ(read_manifest(run)["steps"], 20);
  // Another --set: the run of 0.1 s is not this point's any more, it runs again.
  const auto again = with("0.2s");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("was of another scenario or --dds: again"), std::string::npos)
      << again.output;
  EXPECT_EQ(read_manifest(run)["steps"], 40);
  EXPECT_NE(with("0.2s").output.find("(1 already done before this sweep)"), std::string::npos);
  // A sweep holding the directory (its sweep.lock): a second one is refused, nothing runs.
  const int fd = ::open((dir + "/sweep.lock").c_str(), O_RDWR | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const auto refused = with("0.3s");
  ::close(fd);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.output.find("in use by another cosim sweep"), std::string::npos)
      << refused.output;
  EXPECT_EQ(read_manifest(run)["steps"], 40);
}

TEST(Sweep, ASigintToTheSweepAloneEndsItsRunsKeepsTheirRowsAndLeavesNoProcess) {
  // Not the process group (Ctrl-C): the sweep's pid only, as a script or a job manager sends it.
  const std::string dir = scratch_dir("sweep_sigint");
  const pid_t pid = start_background(
      bin_dir() + "/cosim",
      {"sweep", scenario("cmg_initial_state"), "--grid", "sensor.delay=0ms,1ms,2ms", "--set",
       "duration=300s", "--jobs", "2", "--out", dir, "--quiet"},
      dir + ".log");
  const std::string first = dir + "/runs/sensor.delay=0ms__seed=1/plant.state.csv";
  ASSERT_TRUE(wait_for_lines(first, 200)) << read_file(dir + ".log");
  ::kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130) << read_file(dir + ".log");
  EXPECT_NE(read_file(dir + ".log").find("the same command resumes"), std::string::npos);
  // Both runs going on got the signal: aborted rows, manifests, no process left.
  const auto rows = csv_rows(dir + "/results.csv");
  ASSERT_EQ(rows.size(), 3u) << read_file(dir + "/results.csv");
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i][1], "aborted");
  EXPECT_TRUE(processes_matching(dir + "/runs/").empty());
}

TEST(Sweep, BadInputIsOneLineAndNothingRuns) {
  const std::string dir = scratch_dir("sweep_bad");
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"--grid", "sensor.dleay=1ms,2ms"}, "'dleay' is not a setting of service cmg_sensor"},
      {{"--grid", "sensor.delay="}, "--grid sensor.delay: no values"},
      {{"--grid", "sensor.delay=1ms,-2ms"}, "a duration cannot be negative"},
      {{"--bisect", "sensor.delay=5ms:1ms", "--tol", "1ms", "--until", "wall_s > 1"},
       "LO must be smaller than HI"},
      {{"--bisect", "sensor.delay=1ms:5ms", "--tol", "1ms", "--until", "wall_s ~ 1"},
       "OP must be one of"},
      {{"--grid", "sensor.delay=1ms,2ms", "--plot", "metrics.settle_tmie_s"},
       "--plot: no run of " + scenario("cmg_jitter") +
           " reports 'metrics.settle_tmie_s' (its results.csv columns: steps_per_s, wall_s, "
           "sensor.delay, metrics.energy_eq25, metrics.final_theta_x"},
      {{"--bisect", "sensor.delay=1ms:5ms", "--tol", "1ms", "--until", "envelope_ratio > 1"},
       "--until: no run of " + scenario("cmg_jitter") + " reports 'envelope_ratio'"},
      {{}, "give --grid"}};
  for (const auto& c : cases) {
    std::vector<std::string> a = {scenario("cmg_jitter"), "--out", dir};
    a.insert(a.end(), c.args.begin(), c.args.end());
    const auto r = sweep(a);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << r.output;
    EXPECT_EQ(lines_of(r.output).size(), 1u) << r.output;
    EXPECT_FALSE(fs::exists(dir)) << "the refused sweep left its --out behind";
  }
  // A directory that was there before stays, with what it held.
  fs::create_directories(dir);
  std::ofstream(dir + "/notes.txt") << "mine\n";
  EXPECT_EQ(sweep({scenario("cmg_jitter"), "--out", dir, "--grid", "sensor.dleay=1ms"}).exit_code,
            2);
  EXPECT_EQ(read_file(dir + "/notes.txt"), "mine\n");
}

TEST(Sweep, ALargeGridSaysItChecksItsRunsAndABadLastPointStillStopsIt) {
  // 1000 points (500 delays x 2 seeds), the last delay refused: every point is checked before
  // any runs, with a line every 500, then the one error line.
  std::string values;
  for (int us = 1; us < 500; ++us) values += std::to_string(us) + "us,";
  values += "-1ms";
  const std::string dir = scratch_dir("sweep_large_grid");
  const auto r = sweep(
      {scenario("cmg_jitter"), "--out", dir, "--seeds", "2", "--grid", "sensor.delay=" + values});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const auto lines = lines_of(r.output);
  ASSERT_EQ(lines.size(), 3u) << r.output;
  EXPECT_EQ(lines[0], "[sweep] checking 1000 runs before any starts");
  EXPECT_EQ(lines[1], "[sweep] checked 500 of 1000");
  EXPECT_NE(lines[2].find("a duration cannot be negative"), std::string::npos) << lines[2];
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Sweep, BisectFindsTheTendonArmsDelayBoundary) {
  const std::string dir = scratch_dir("sweep_bisect");
  const auto r =
      sweep({scenario("tendon_delay"), "--bisect", "actuator.delay=20ms:50ms", "--tol", "1ms",
             "--until", "metrics.envelope_ratio > 1", "--set", "duration=6s", "--out", dir});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto b = nlohmann::json::parse(read_file(dir + "/bisect.json"));
  const double below = b["below_value"], above = b["above_value"];
  EXPECT_LE(above - below, 0.001 + 1e-12);
  // The exactly discretised linear loop loses stability at 32.6 ms (tendon_design margin --h
  // 0.005); the clamped, nonlinear arm within a few ms of it.
  EXPECT_GT(below, 0.028);
  EXPECT_LT(above, 0.038);
  EXPECT_EQ(b["key"], "actuator.delay");
  EXPECT_GE(b["runs"].size(), 6u);
  std::printf("bisected boundary: between %.4f and %.4f s\n", below, above);
}

// Away from upright, with the delay in the sensor: the co-simulated boundary at (alpha, beta) =
// (30, 45) deg (the target of Figure 4-1) against the sampled-data critical delay that
// `tendon_design margin` computes for that set-point's linearisation (delay_margin.hpp). Where
// the delay sits does not matter to the linear loop; the co-simulation measures it in the sensor.
TEST(Sweep, BisectAwayFromUprightMatchesTheSampledDataMargin) {
  const auto m = run_command(bin_dir() + "/tendon_design margin --alpha 30 --beta 45 --h 0.005");
  ASSERT_EQ(m.exit_code, 0) << m.output;
  const double critical = nlohmann::json::parse(m.output)["sampled_critical_delay_s"];
  const std::string dir = scratch_dir("sweep_bisect_30_45");
  const auto r = sweep({scenario("tendon_delay"),
                        "--bisect",
                        "sensor.delay=20ms:50ms",
                        "--tol",
                        "0.5ms",
                        "--until",
                        "metrics.envelope_ratio > 1",
                        "--set",
                        "duration=6s",
                        "--set",
                        "controller.target.alpha=30",
                        "--set",
                        "controller.target.beta=45",
                        "--set",
                        "plant.initial_state.theta=0.3814",
                        "--set",
                        "plant.initial_state.phi=0.3876",
                        "--out",
                        dir,
                        "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto b = nlohmann::json::parse(read_file(dir + "/bisect.json"));
  const double below = b["below_value"], above = b["above_value"];
  std::printf("(30, 45) deg: analytic %.4f s, co-simulated %.4f-%.4f s\n", critical, below, above);
  // The clamped, nonlinear arm 0.02 rad off its target, over 6 s, against the linear loop:
  // within 1 ms (the upright study, cosim study delay_margin, finds them within 0.5 ms).
  EXPECT_LT(below, critical + 1e-3);
  EXPECT_GT(above, critical - 1e-3);
}
