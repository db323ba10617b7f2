// The SDK's worked example (docs/extending.md, controller_services/cmg_pd/) as a user would run
// it: a service brought in by its own folder's service file, found in the catalog, checked by its
// own set-up before anything starts, and run against the native CMG plant. The closed loop is the
// critically damped oscillator the law asks each axis for (eq. 23 with eqs. 26, 27, 40, 41):
// x1'' = -kp x1 - kd x1' with the acceleration held over each 5 ms step (the command of step k
// comes from the measurement of step k). The recording is checked against that loop stepped
// exactly (a double integrator under a held input), and against the continuous solution
// x1(t) = x0 (1 + w t) e^(-w t), w = sqrt(kp) = 0.2 rad/s, from which the hold moves it by
// about w h / 2 of x0. Tolerances: 1e-6 of x0 from the held loop, 5e-4 of x0 from the
// continuous solution, 1e-6 of x0 on the y axis (at rest at 0).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

#include "cosim/core/csv_signal_file.hpp"
#include "run_helpers.hpp"

using namespace cosim::testing;

namespace {

TEST(SdkExample, TheCatalogListsTheServiceOfItsOwnFolder) {
  const auto r = run_cosim({"services"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("cmg_pd             SDK example: a PD law on the CMG platform"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("    in  measurement  CmgMeasurement\n    out command      CmgCommand"),
            std::string::npos)
      << r.output;
}

TEST(SdkExample, ItsOwnSetUpRefusesABadGainBeforeAnythingStarts) {
  for (const std::string command : {"validate", "run"}) {
    std::vector<std::string> args = {command, scenario("cmg_pd"), "--set", "controller.kp=-1"};
    if (command == "run") args.insert(args.end(), {"--out", scratch_dir("sdk_bad_gain")});
    const auto r = run_cosim(args, 60);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(r.output,
              "error: --set controller.kp: participant 'controller': 'kp' must be > 0 (1/s^2)\n");
  }
}

TEST(SdkExample, TheClosedLoopIsTheCriticallyDampedOscillatorAskedFor) {
  const std::string dir = scratch_dir("sdk_example");
  const auto r = run_cosim({"run", scenario("cmg_pd"), "--out", dir, "--quiet"}, 300);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cosim::CsvTable state = cosim::read_csv_table(dir + "/plant.state.csv");
  const int t = state.require_column("t");
  const int x1 = state.require_column("theta_x");
  const int x3 = state.require_column("theta_y");
  ASSERT_EQ(state.rows.size(), 6000u);
  const double x0 = 7.5e-4, w = 0.2, kp = 0.04, kd = 0.4, h = 0.005;
  double held_x = x0, held_v = 0;  // the loop stepped exactly under the held acceleration
  double worst_held = 0, worst_continuous = 0, worst_y = 0;
  for (const auto& row : state.rows) {
    worst_held = std::max(worst_held, std::abs(row[x1] - held_x));
    const double continuous = x0 * (1 + w * row[t]) * std::exp(-w * row[t]);
    worst_continuous = std::max(worst_continuous, std::abs(row[x1] - continuous));
    worst_y = std::max(worst_y, std::abs(row[x3]));
    const double a = -kp * held_x - kd * held_v;
    held_x += h * held_v + h * h / 2 * a;
    held_v += h * a;
  }
  std::printf(
      "largest |x1 - held loop| = %.3g rad, |x1 - continuous| = %.3g rad, |x3| = %.3g rad "
      "(x0 = %g)\n",
      worst_held, worst_continuous, worst_y, x0);
  // Measured: 5.6e-11 rad from the held loop (CVODE's tolerance and the coupling terms' rounding),
  // 1.4e-7 rad (1.9e-4 of x0) from the continuous solution.
  EXPECT_LT(worst_held, 1e-6 * x0);
  EXPECT_LT(worst_continuous, 5e-4 * x0);
  EXPECT_LT(worst_y, 1e-6 * x0);  // the y axis, at rest at 0, stays there
}

// The example plant (plant_services/cmg_linear/) under the example law: both from their own
// folders. The linearized platform has none of eq. (23)'s products, so the loop is the held loop
// above but for the coupling terms the law cancels and this plant lacks (second order in the
// gimbal angles): within 1e-6 of x0 again. A standby plant takes over mid-run with its state
// handed over (on_state), and the recording does not change by a bit.
TEST(SdkExample, TheExamplePlantUnderTheExampleLawIsTheHeldLoop) {
  const std::string dir = scratch_dir("sdk_example_plant");
  std::string text = read_file(scenario("cmg_pd"));
  const std::string plant = text.substr(text.find("  plant:\n"));
  text.replace(text.find("  plant:\n"), plant.find("  sensor:\n"),
               "  plant:\n    service: cmg_linear_plant\n"
               "    initial_state: {theta_x: 7.5e-4}\n"
               "    inputs: {command: controller.command}\n");
  const std::string file = dir + ".yaml";
  std::ofstream(file) << text;
  auto r = run_cosim({"run", file, "--out", dir, "--quiet"}, 300);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cosim::CsvTable state = cosim::read_csv_table(dir + "/plant.state.csv");
  const int x1 = state.require_column("theta_x");
  const double x0 = 7.5e-4, kp = 0.04, kd = 0.4, h = 0.005;
  double held_x = x0, held_v = 0, worst = 0;
  for (const auto& row : state.rows) {
    worst = std::max(worst, std::abs(row[x1] - held_x));
    const double a = -kp * held_x - kd * held_v;
    held_x += h * held_v + h * h / 2 * a;
    held_v += h * a;
  }
  std::printf("largest |x1 - held loop| = %.3g rad\n", worst);
  EXPECT_LT(worst, 1e-6 * x0);
  // A standby plant, swapped in at 10 s with the state handed over.
  const std::string swapped = dir + "_swap";
  r = run_cosim({"run", file, "--out", swapped, "--quiet", "--set",
                 "participants.plant_b={service: cmg_linear_plant, role: plant, standby: true, "
                 "inputs: {command: controller.command}}",
                 "--set", "swaps=[{at: 10s, role: plant, to: plant_b, strict: true}]"},
                300);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_manifest(swapped);
  ASSERT_EQ(events_of_kind(m, "swap").size(), 1u) << m.dump();
  ASSERT_EQ(events_of_kind(m, "handover").size(), 1u) << m.dump();
  // With a standby each instance is recorded with a `shadow` column: the active rows of the two,
  // by step, are the run without a standby.
  std::map<long long, std::string> active;
  for (const std::string instance : {"plant", "plant_b"}) {
    const auto lines = lines_of(read_file(swapped + "/" + instance + ".state.csv"));
    for (std::size_t i = 1; i < lines.size(); ++i)
      if (lines[i].ends_with(",0"))
        active[std::stoll(lines[i])] = lines[i].substr(0, lines[i].size() - 2);
  }
  const auto lines = lines_of(read_file(dir + "/plant.state.csv"));
  ASSERT_EQ(active.size() + 1, lines.size());
  for (std::size_t i = 1; i < lines.size(); ++i)
    EXPECT_EQ(active[static_cast<long long>(i - 1)], lines[i]) << "step " << i - 1;
}

}  // namespace
