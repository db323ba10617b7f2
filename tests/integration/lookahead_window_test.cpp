// The lookahead window (issue 12): grants up to W steps ahead of the dones, dones every W / 2
// steps. Determinism is not negotiable: every window gives the same bytes as strict lock step,
// on every vendor, with open producers (a disturbance runs ahead), sub-step sample parts (a
// jittery sensor) and the tendon arm's two phases; runs that must not get a window do not.
#include <gtest/gtest.h>

#include <filesystem>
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
