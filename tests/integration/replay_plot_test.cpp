// `cosim plot` and `cosim replay` (issue 16) with real processes: plots of real runs (PNG size,
// the events in the script, errors that name what exists), and replays of a recorded run with
// the same and with a different controller, checked against the recording on disk.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace cosim::testing;

namespace {

struct PngSize {
  std::uint32_t width = 0, height = 0;
};

// The IHDR of a PNG file (width and height, big-endian after the signature and chunk header).
PngSize png_size(const std::string& path) {
  const std::string b = read_file(path);
  if (b.size() < 24 || b.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || b.compare(12, 4, "IHDR") != 0)
    return {};
  auto be32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(b[at])) << 24) |
           (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
  };
  return {be32(16), be32(20)};
}

// One recorded CMG initial-state run for every test of this file (3 s, 600 steps).
const std::string& recorded_cmg_run() {
  static const std::string dir = [] {
    const std::string d = scratch_dir("replay_recorded");
    const auto r = run_cosim({"run", scenario("cmg_initial_state"), "--quiet", "--out", d});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

}  // namespace

TEST(CosimPlot, DefaultIsThePlantStateOnePanelPerFieldAndAPng) {
  const std::string run = recorded_cmg_run();
  const std::string png = scratch_dir("plot_default") + ".png";
  const auto r = run_cosim({"plot", run, "--out", png});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("plot: " + png), std::string::npos) << r.output;
  // Ten state fields: two columns of five panels (plot_command.cpp: 1400 x (120 + 5 x 260)).
  const PngSize s = png_size(png);
  EXPECT_EQ(s.width, 1400u);
  EXPECT_EQ(s.height, 1420u);
  EXPECT_GT(fs::file_size(png), 20000u);  // ten drawn panels, not an empty canvas
  // The plant's saturation events are marked, and every field of the state is drawn.
  fs::path gp = png;
  const std::string script = read_file(gp.replace_extension(".gp").string());
  EXPECT_NE(script.find("saturation |theta1_dot| <= 5 deg/s"), std::string::npos) << script;
  for (const char* f : {"theta_x", "theta_y_dot", "theta3_dot"})
    EXPECT_NE(script.find("'plant.state." + std::string(f) + "'"), std::string::npos) << f;
}

TEST(CosimPlot, ChosenFieldsOfSeveralSignals) {
  const std::string run = recorded_cmg_run();
  const std::string png = scratch_dir("plot_fields") + ".png";
  const auto r =
      run_cosim({"plot", run, "plant.state.theta_x", "controller.command.u2", "--out", png});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const PngSize s = png_size(png);
  EXPECT_EQ(s.width, 1000u);  // one column of two panels
  EXPECT_EQ(s.height, 640u);
}

TEST(CosimPlot, ADirectoryAsOutHoldsPlotPng) {
  const std::string run = recorded_cmg_run();
  const std::string dir = scratch_dir("plot_into_dir");
  fs::create_directories(dir);
  const auto r = run_cosim({"plot", run, "plant.state.theta_x", "--out", dir});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string png = (fs::path(dir) / "plot.png").string();
  EXPECT_NE(r.output.find("plot: " + png), std::string::npos) << r.output;
  EXPECT_EQ(png_size(png).width, 1000u);
}

TEST(CosimPlot, BadFieldSignalOrDirectoryIsOneLineNamingWhatExists) {
  const std::string run = recorded_cmg_run();
  auto r = run_cosim({"plot", run, "plant.state.theta_q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: signal plant.state has no field 'theta_q' (fields: theta_x, "
                          "theta_x_dot, theta_y"),
            std::string::npos)
      << r.output;
  r = run_cosim({"plot", run, "plnt.state.theta_x"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("'plnt.state.theta_x' names no recorded signal of " + run +
                          " (signals: controller.command, plant.saturation, plant.state, "
                          "sensor.draws, sensor.measurement;"),
            std::string::npos)
      << r.output;
  r = run_cosim({"plot", run + "_missing"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: no such run directory: " + run + "_missing"), std::string::npos)
      << r.output;
  // Bad input writes nothing.
  const std::string png = scratch_dir("plot_bad") + ".png";
  r = run_cosim({"plot", run, "plant.state.theta_q", "--out", png});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(png));
}

TEST(CosimRun, PlotFlagWritesThePlotAndTheSummaryNamesTheSwap) {
  const std::string dir = scratch_dir("run_plot_swap");
  const auto r = run_cosim({"run", scenario("cmg_swap"), "--quiet", "--plot", "--out", dir});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("swap         step 200 (t = 1 s): controller -> controller_b "
                          "(scheduled)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("plot         " + dir + "/plot.png"), std::string::npos) << r.output;
  EXPECT_EQ(png_size(dir + "/plot.png").width, 1400u);
  // The swap is a labelled vertical line at t = 1 s.
  const std::string script = read_file(dir + "/plot.gp");
  EXPECT_NE(script.find("set arrow from 1, graph 0 to 1, graph 1"), std::string::npos) << script;
  EXPECT_NE(script.find("'swap controller->controller_b' at 1, graph"), std::string::npos);
  // Without --plot the summary says how to draw it.
  const auto plain = run_cosim(
      {"run", scenario("cmg_step"), "--quiet", "--set", "duration=0.1s", "--out", dir + "_noplot"});
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_NE(plain.output.find("plot         cosim plot " + dir + "_noplot"), std::string::npos)
      << plain.output;
  EXPECT_FALSE(fs::exists(dir + "_noplot/plot.png"));
  // An MCAP-only recording has no CSV for `cosim plot`: the summary does not offer it.
  const auto mcap = run_cosim({"run", scenario("cmg_step"), "--quiet", "--set", "duration=0.1s",
                               "--set", "recorder.format=mcap", "--out", dir + "_mcap"});
  ASSERT_EQ(mcap.exit_code, 0) << mcap.output;
  EXPECT_NE(mcap.output.find("plot         no CSV recording to plot (recorder.format: mcap)"),
            std::string::npos)
      << mcap.output;
}

TEST(CosimReplay, SameControllerIsByteIdenticalWithNoDeparture) {
  const std::string run = recorded_cmg_run();
  const std::string out = scratch_dir("replay_same");
  const auto r =
      run_cosim({"replay", run, "--replace", "controller=cmg_time_optimal", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("controller.command: no departure in 600 steps; byte-identical to the "
                          "recording"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("open loop"), std::string::npos);
  // Compared here too, not only by cosim: the live controller's recording, and the replayed
  // plant and sensor, are the recorded bytes.
  for (const char* f : {"controller.command.csv", "plant.state.csv", "sensor.measurement.csv",
                        "plant.saturation.csv"})
    EXPECT_EQ(read_file(out + "/" + f), read_file(run + "/" + f)) << f;
  const auto m = read_manifest(out);
  EXPECT_EQ(m["status"], "completed");
  for (const auto& p : m["participants"])
    if (p["name"] == "plant" || p["name"] == "sensor") {
      EXPECT_EQ(p["service"], "replay_source");
    }
  const auto rep = nlohmann::json::parse(read_file(out + "/replay.json"));
  EXPECT_TRUE(rep["first_departure_step"].is_null());
  EXPECT_TRUE(rep["signals"][0]["byte_identical"].get<bool>());
  EXPECT_GT(png_size(out + "/replay.png").width, 0u);
}

TEST(CosimReplay, DifferentLawDepartsAtAStepAfterZeroWithADiffTable) {
  const std::string run = recorded_cmg_run();
  const std::string out = scratch_dir("replay_energy");
  const auto r = run_cosim({"replay", run, "--replace",
                            "controller={service: cmg_time_energy, k_bar: 0.2}", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rep = nlohmann::json::parse(read_file(out + "/replay.json"));
  ASSERT_TRUE(rep["first_departure_step"].is_number()) << rep.dump(2);
  const long long first = rep["first_departure_step"].get<long long>();
  EXPECT_GT(first, 0);
  EXPECT_NE(r.output.find("controller.command: departs at step " + std::to_string(first)),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("field        first step"), std::string::npos) << r.output;
  // The reported step is the first row where the two recordings differ, and before it they are
  // the same bytes.
  const auto a = lines_of(read_file(run + "/controller.command.csv"));
  const auto b = lines_of(read_file(out + "/controller.command.csv"));
  ASSERT_EQ(a.size(), b.size());
  for (long long k = 0; k < first; ++k) EXPECT_EQ(a[k + 1], b[k + 1]) << "step " << k;
  EXPECT_NE(a[first + 1], b[first + 1]);
  // Open loop: the recorded plant is replayed unchanged.
  EXPECT_EQ(read_file(out + "/plant.state.csv"), read_file(run + "/plant.state.csv"));
  // A per-field table: each field's first step is at or after the signal's.
  for (const auto& f : rep["signals"][0]["fields"])
    if (f["first_departure_step"].is_number()) {
      EXPECT_GE(f["first_departure_step"].get<long long>(), first);
    }
}

TEST(CosimReplay, TendonTwoPhaseControllerReplaysByteIdentical) {
  const std::string run = scratch_dir("replay_tendon_recorded");
  auto r = run_cosim({"run", scenario("tendon_move"), "--quiet", "--out", run});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string out = scratch_dir("replay_tendon");
  r = run_cosim({"replay", run, "--replace", "controller=tendon_two_phase", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("controller.command: no departure in 400 steps; byte-identical"),
            std::string::npos)
      << r.output;
  // The phase switch happens at the same step as recorded.
  auto phase_step = [](const nlohmann::json& m) {
    for (const auto& e : m["events"])
      if (e["kind"] == "phase") return e["step"].get<long long>();
    return -1LL;
  };
  EXPECT_GT(phase_step(read_manifest(run)), 0);
  EXPECT_EQ(phase_step(read_manifest(out)), phase_step(read_manifest(run)));
  // A changed law (the memo's table mode) departs.
  r = run_cosim({"replay", run, "--replace", "controller={mode: table}", "--out", out + "_table"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rep = nlohmann::json::parse(read_file(out + "_table/replay.json"));
  EXPECT_TRUE(rep["first_departure_step"].is_number()) << r.output;
}

TEST(CosimReplay, BadInputNamesTheProblem) {
  const std::string run = recorded_cmg_run();
  auto r = run_cosim({"replay", run, "--replace", "ctrl=cmg_time_optimal"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: --replace: the recorded run has no role 'ctrl' (roles: "
                          "controller, plant, sensor)"),
            std::string::npos)
      << r.output;
  r = run_cosim({"replay", run, "--replace", "controller=cmg_time_optimus"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown service 'cmg_time_optimus'"), std::string::npos) << r.output;
  // A setting the live participant's own set-up refuses: exit 2 before anything runs or is
  // printed, naming --replace; no replay.yaml is left behind.
  const std::string bad_out = scratch_dir("replay_bad_setting");
  r = run_cosim({"replay", run, "--replace", "controller={alpha: -1}", "--out", bad_out});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --replace controller={alpha: -1}: the replay scenario is "
                          "refused:"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("'alpha' must be > 0"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("replay of "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(bad_out + "/replay.yaml"));
  r = run_cosim({"replay", run + "_missing", "--replace", "controller=cmg_time_optimal"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: no such run directory"), std::string::npos) << r.output;
  // A recording without the signal the controller reads: refused, naming it.
  const std::string partial = scratch_dir("replay_partial");
  r = run_cosim(
      {"run", scenario("cmg_time_energy"), "--quiet", "--set", "duration=0.1s", "--out", partial});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_cosim({"replay", partial, "--replace", "controller=cmg_time_optimal"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("holds no sensor.measurement, which 'controller' reads as its input "
                          "'measurement'"),
            std::string::npos)
      << r.output;
}
