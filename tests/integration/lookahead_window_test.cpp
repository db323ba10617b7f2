// The lookahead window (issue 12): grants up to W steps ahead of the dones, dones every W / 2
// steps. Determinism is not negotiable: every window gives the same bytes as strict lock step,
// on every vendor, with open producers (a disturbance runs ahead), sub-step sample parts (a
// jittery sensor) and the tendon arm's two phases; runs that must not get a window do not.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace cosim::testing;

namespace {

// Runs `scenario_name` with --window W into a fresh directory; returns it.
std::string run_with_window(const std::string& scenario_name, int window, const std::string& dds,
                            const std::vector<std::string>& extra = {}) {
  const std::string dir =
      scratch_dir("window_" + scenario_name + "_" + dds + "_" + std::to_string(window) +
                  (extra.empty() ? "" : "_set" + std::to_string(extra.size())));
  std::vector<std::string> args = {"run",      scenario(scenario_name), "--out",  dir, "--dds", dds,
                                   "--window", std::to_string(window),  "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cosim(args);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["window"], window);
  return dir;
}

// Every CSV of `a` exists in `b` with the same bytes (and there is at least one).
void expect_same_csvs(const std::string& a, const std::string& b) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    if (e.path().extension() != ".csv") continue;
    ++n;
    const std::string other = b + "/" + e.path().filename().string();
    const auto r = run_command("cmp '" + e.path().string() + "' '" + other + "'");
    EXPECT_EQ(r.exit_code, 0) << "cmp " << e.path() << " " << other << ": " << r.output;
  }
  EXPECT_GT(n, 2) << a;
}

}  // namespace

TEST(LookaheadWindow, TheDemoIsByteIdenticalForEveryWindowAndVendor) {
  // cmg_step has a disturbance source with no inputs: inside a window it runs ahead.
  const std::string strict = run_with_window("cmg_step", 1, "cyclone");
  for (const char* dds : {"cyclone", "fast", "mixed"})
    for (const int w : {2, 8, 32}) expect_same_csvs(strict, run_with_window("cmg_step", w, dds));
}

TEST(LookaheadWindow, SubStepPartsOfAJitterySensorAreByteIdentical) {
  const std::string strict = run_with_window("cmg_jitter", 1, "cyclone");
  expect_same_csvs(strict, run_with_window("cmg_jitter", 8, "cyclone"));
  expect_same_csvs(strict, run_with_window("cmg_jitter", 8, "fast"));
}

TEST(LookaheadWindow, TheTendonTwoPhaseMoveIsByteIdentical) {
  const std::string strict = run_with_window("tendon_move", 1, "cyclone");
  expect_same_csvs(strict, run_with_window("tendon_move", 8, "mixed"));
}

TEST(LookaheadWindow, AStandbyRunSwapsOnTheSameStepForEveryWindowAndVendor) {
  // cmg_swap: a shadowing standby, swapped in at step 200. The window is cut before the swap;
  // every file, the per-instance command files and their shadow column included, is the same.
  const std::string strict = run_with_window("cmg_swap", 1, "cyclone");
  for (const char* dds : {"cyclone", "fast"})
    for (const int w : {8, 32}) {
      const std::string dir = run_with_window("cmg_swap", w, dds);
      expect_same_csvs(strict, dir);
      const auto swaps = events_of_kind(read_manifest(dir), "swap");
      ASSERT_EQ(swaps.size(), 1u);
      EXPECT_EQ(swaps[0]["step"], 200);
    }
  // Two laws, swapped at a step that is no window's end (333), and back at 700 (of 1000).
  const std::vector<std::string> laws = {
      "--set",
      "controller_b.service=cmg_time_energy",
      "--set",
      "controller_b.k_bar=0.2",
      "--set",
      "duration=5s",
      "--set",
      "swaps=[{at_step: 333, role: controller, to: controller_b}, {at_step: 700, role: "
      "controller, to: controller}]"};
  expect_same_csvs(run_with_window("cmg_swap", 1, "cyclone", laws),
                   run_with_window("cmg_swap", 32, "cyclone", laws));
}

TEST(LookaheadWindow, ARunAbortedByAFailedStepKeepsTheSameStepsForEveryWindowAndVendor) {
  // The Python law raises at step 301: every participant first completes steps 0..300 (the
  // drain), so the manifest and the recording are strict lock step's, not the last done's
  // (with a window of 32, dones come every 16 steps: 288 before the drain).
  auto aborted = [](int window, const std::string& dds) {
    const std::string dir = scratch_dir("window_failed_" + dds + "_" + std::to_string(window));
    const auto r = run_cosim(
        {"run", scenario("cmg_python_controller"), "--out", dir, "--quiet", "--dds", dds,
         "--window", std::to_string(window), "--set",
         "controller.script=" + source_dir() + "/tests/integration/python/fail_at_step.py", "--set",
         "controller.settings.fail_at=301"});
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("run aborted at step 301: participant 'controller' failed at step 301"),
              std::string::npos)
        << r.output;
    const auto m = read_manifest(dir);
    EXPECT_EQ(m["status"], "aborted");
    EXPECT_EQ(m["steps"], 301) << dds << " window " << window;
    EXPECT_EQ(m["steps_recorded"], 301) << dds << " window " << window;
    return dir;
  };
  const std::string strict = aborted(1, "cyclone");
  expect_same_csvs(strict, aborted(32, "cyclone"));
  expect_same_csvs(strict, aborted(8, "fast"));
  expect_same_csvs(strict, aborted(32, "mixed"));
}

TEST(LookaheadWindow, AnOpenLoopSourceRunningAheadOfAFailedPlantIsCutAtTheSameStep) {
  // The plant's command replayed from a CSV whose row 301 is NaN: the plant fails at step 301
  // while the replay source (no inputs) has run up to a window ahead of it. Processes and
  // threads, strict lock step and a window of 32: steps 0..300, the same bytes.
  const std::string recorded = scratch_dir("window_nan_recorded");
  auto r = run_cosim({"run", scenario("cmg_initial_state"), "--out", recorded, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string commands = recorded + "/command_nan.csv";
  {
    std::istringstream in(read_file(recorded + "/controller.command.csv"));
    std::ofstream out(commands);
    std::string line;
    for (int n = 0; std::getline(in, line); ++n) {
      if (n == 302) {  // step,t,u1,u2,u3 of step 301: u1 becomes nan
        const auto u1 = line.find(',', line.find(',') + 1) + 1;
        line = line.substr(0, u1) + "nan" + line.substr(line.find(',', u1));
      }
      out << line << "\n";
    }
  }
  const std::string yaml = recorded + "/nan_command.yaml";
  std::ofstream(yaml) << "name: nan_command\nstep: 5ms\nduration: 3s\nparticipants:\n"
                         "  plant:\n    service: cmg_plant\n    model: simplified\n"
                         "    initial_state: {theta_x: 7.5e-4}\n"
                         "    inputs: {command: controller.command}\n"
                         "  controller:\n    service: replay_source\n"
                         "    outputs: {command: CmgCommand}\n    files: {command: "
                      << commands << "}\n  recorder:\n    service: recorder\n";
  auto aborted = [&](int window, const std::string& placement) {
    const std::string dir = scratch_dir("window_nan_" + placement + std::to_string(window));
    std::vector<std::string> args = {
        "run", yaml, "--out", dir, "--quiet", "--window", std::to_string(window)};
    if (placement == "inproc") args.push_back("--inproc");
    const auto run = run_cosim(args);
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find("participant 'plant' failed at step 301"), std::string::npos)
        << run.output;
    const auto m = read_manifest(dir);
    EXPECT_EQ(m["steps"], 301) << placement << " window " << window;
    EXPECT_EQ(m["steps_recorded"], 301) << placement << " window " << window;
    return dir;
  };
  const std::string strict = aborted(1, "processes");
  expect_same_csvs(strict, aborted(32, "processes"));
  expect_same_csvs(strict, aborted(1, "inproc"));
  expect_same_csvs(strict, aborted(32, "inproc"));
}

TEST(LookaheadWindow, TheSchedulingPolicyDoesNotChangeTheBytes) {
  // Unpaced runs start their participants under SCHED_BATCH; the same run under the normal
  // policy, and in strict lock step, gives the same recording.
  const std::string batch = run_with_window("cmg_step", 32, "cyclone");
  EXPECT_EQ(read_manifest(batch)["scheduling"], "batch");
  const std::string normal = run_with_window("cmg_step", 1, "fast", {"--sched", "normal"});
  EXPECT_EQ(read_manifest(normal)["scheduling"], "normal");
  expect_same_csvs(batch, normal);
}

TEST(LookaheadWindow, PacedRunsKeepStrictLockStep) {
  const std::string paced = scratch_dir("window_paced");
  auto r = run_cosim({"run", scenario("cmg_step"), "--out", paced, "--quiet", "--pace", "50",
                      "--set", "duration=0.5s"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_manifest(paced)["window"], 1);
  EXPECT_EQ(read_manifest(paced)["scheduling"], "normal") << "a paced run's wake-ups are deadlines";
  // The default:
  const std::string plain = scratch_dir("window_default");
  r = run_cosim({"run", scenario("cmg_step"), "--out", plain, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_manifest(plain)["window"], 32);
  EXPECT_EQ(read_manifest(plain)["scheduling"], "batch");
  const std::string swap = scratch_dir("window_swap");
  r = run_cosim({"run", scenario("cmg_swap"), "--out", swap, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_manifest(swap)["window"], 32) << "standbys too";
  EXPECT_EQ(read_manifest(swap)["scheduling"], "normal")
      << "a sample with two consumers: under batch the active one waits for the second send";
}

TEST(LookaheadWindow, AWindowPastTheDataTopicsDepthIsRefused) {
  const auto r =
      run_cosim({"run", scenario("cmg_step"), "--out", scratch_dir("window_33"), "--window", "33"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--window must be 1 to 32 (1 = strict lock step), got 33"),
            std::string::npos)
      << r.output;
}
