// `cosim run --inproc`: every participant a thread of the orchestrator's process over the
// in-process transport. Each test runs the same scenario over Cyclone (processes) and in-process
// and compares what lands on disk byte for byte, and how a failing run ends.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace cosim::testing;

namespace {

struct PlacedRun {
  std::string dir;
  CommandResult result;
};

PlacedRun run_scenario(const std::string& label, const std::string& name, bool inproc,
                       const std::vector<std::string>& sets = {}) {
  PlacedRun r;
  r.dir = scratch_dir("inproc_" + label + (inproc ? "_inproc" : "_cyclone"));
  std::vector<std::string> args = {"run", scenario(name), "--out", r.dir, "--quiet"};
  if (inproc) args.push_back("--inproc");
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  r.result = run_cosim(args, 300);
  return r;
}

// The recordings of a run directory: every *.csv and recording.mcap.
std::set<std::string> recordings_in(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename();
    if (e.path().extension() == ".csv" || f == "recording.mcap") out.insert(f);
  }
  return out;
}

void expect_same_recordings(const std::string& dds, const std::string& inproc) {
  const auto files = recordings_in(dds);
  EXPECT_FALSE(files.empty());
  EXPECT_EQ(recordings_in(inproc), files);
  for (const auto& f : files) {
    const auto r = run_command("cmp '" + dds + "/" + f + "' '" + inproc + "/" + f + "'");
    EXPECT_EQ(r.exit_code, 0) << f << ": " << r.output;
  }
}

void expect_inproc_manifest(const nlohmann::json& m) {
  EXPECT_EQ(m["placement"], "inproc");
  EXPECT_EQ(m["dds"], "inproc");
  EXPECT_EQ(m["orchestrator"]["dds"], "inproc");
  // Threads of the orchestrator: its pid is theirs.
  for (const auto& p : m["participants"]) {
    EXPECT_EQ(p["dds"], "inproc") << p.dump();
    EXPECT_EQ(p["pid"], m["orchestrator"]["pid"]) << p.dump();
  }
}

}  // namespace

TEST(InprocRun, CmgInitialStateRecordsTheCycloneRunsCsvAndMcapByteForByte) {
  const std::vector<std::string> both = {"recorder.format=both"};
  const PlacedRun dds = run_scenario("cmg_initial", "cmg_initial_state", false, both);
  const PlacedRun in = run_scenario("cmg_initial", "cmg_initial_state", true, both);
  ASSERT_EQ(dds.result.exit_code, 0) << dds.result.output;
  ASSERT_EQ(in.result.exit_code, 0) << in.result.output;
  expect_same_recordings(dds.dir, in.dir);
  EXPECT_TRUE(fs::exists(in.dir + "/plant.state.csv"));
  EXPECT_TRUE(fs::exists(in.dir + "/recording.mcap"));
  const auto m = read_manifest(in.dir);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["steps"], 600);
  expect_inproc_manifest(m);
  ASSERT_EQ(m["participants"].size(), 4u);
  for (const auto& p : m["participants"]) EXPECT_EQ(p["exit_code"], 0) << p.dump();
  EXPECT_FALSE(read_manifest(dds.dir).contains("placement"));  // the contract is unchanged
  EXPECT_EQ(read_manifest(dds.dir)["metrics"], m["metrics"]);
  // No per-participant logs in-process: their lines went to cosim's stderr.
  EXPECT_TRUE(fs::is_empty(in.dir + "/logs"));
  EXPECT_FALSE(fs::is_empty(dds.dir + "/logs"));

  // Nothing outside the process reaches an in-process run.
  const auto swap = run_cosim({"swap", in.dir, "--to", "controller"});
  EXPECT_EQ(swap.exit_code, 2) << swap.output;
  EXPECT_NE(swap.output.find("in-process run"), std::string::npos) << swap.output;
}

TEST(InprocRun, StandbyAndScheduledSwapGiveTheCycloneRunsRecordings) {
  const PlacedRun dds = run_scenario("cmg_swap", "cmg_swap", false);
  const PlacedRun in = run_scenario("cmg_swap", "cmg_swap", true);
  ASSERT_EQ(dds.result.exit_code, 0) << dds.result.output;
  ASSERT_EQ(in.result.exit_code, 0) << in.result.output;
  expect_same_recordings(dds.dir, in.dir);
  EXPECT_TRUE(fs::exists(in.dir + "/controller_b.command.csv"));  // the standby's shadow
  const auto m = read_manifest(in.dir);
  expect_inproc_manifest(m);
  const auto swaps = events_of_kind(m, "swap");
  ASSERT_EQ(swaps.size(), 1u) << m["events"].dump(1);
  EXPECT_EQ(swaps[0]["step"], 200);
  EXPECT_EQ(swaps[0]["to"], "controller_b");
  EXPECT_EQ(swaps[0]["handover_bytes"],
            events_of_kind(read_manifest(dds.dir), "swap")[0]["handover_bytes"]);
}

TEST(InprocRun, TendonTwoPhaseMoveGivesTheCycloneRunsRecordings) {
  // The move alone, and with the controller swapped mid phase 1 (its state handed over).
  for (const std::string name : {"tendon_move", "tendon_move_swap"}) {
    SCOPED_TRACE(name);
    const PlacedRun dds = run_scenario(name, name, false);
    const PlacedRun in = run_scenario(name, name, true);
    ASSERT_EQ(dds.result.exit_code, 0) << dds.result.output;
    ASSERT_EQ(in.result.exit_code, 0) << in.result.output;
    expect_same_recordings(dds.dir, in.dir);
    const auto m = read_manifest(in.dir);
    expect_inproc_manifest(m);
    EXPECT_EQ(read_manifest(dds.dir)["metrics"], m["metrics"]);
    EXPECT_EQ(events_of_kind(m, "swap").size(), name == "tendon_move_swap" ? 1u : 0u);
  }
}

TEST(InprocRun, AStepThatFailsMidRunEndsAsOverDdsAndKeepsEveryCompletedStep) {
  // The tendon plant stops the run at the step where a tendon would have to push.
  const std::vector<std::string> stop = {"plant.on_domain_violation=stop"};
  const PlacedRun dds = run_scenario("tendon_stop", "tendon_step", false, stop);
  const PlacedRun in = run_scenario("tendon_stop", "tendon_step", true, stop);
  EXPECT_EQ(dds.result.exit_code, 1) << dds.result.output;
  EXPECT_EQ(in.result.exit_code, dds.result.exit_code) << in.result.output;
  const auto md = read_manifest(dds.dir);
  const auto mi = read_manifest(in.dir);
  EXPECT_EQ(mi["status"], "aborted");
  EXPECT_GT(mi["steps"].get<int>(), 0);
  // The verdict names the same participant, step and values.
  EXPECT_EQ(mi["failure"], md["failure"]);
  EXPECT_NE(mi["failure"].get<std::string>().find("would have to push"), std::string::npos)
      << mi["failure"];
  // The plant reported its step failed and ended with the same code as its process did.
  for (std::size_t i = 0; i < md["participants"].size(); ++i)
    EXPECT_EQ(mi["participants"][i]["exit_code"], md["participants"][i]["exit_code"])
        << mi["participants"][i].dump();
  // Every completed step is on disk, with the bytes of the DDS run. How many steps the manifest
  // counts as completed, and how far the recorder got before the shutdown, depend on timing in
  // either placement: the rows both runs have are compared.
  const auto files = recordings_in(dds.dir);
  EXPECT_EQ(recordings_in(in.dir), files);
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    const auto a = lines_of(read_file(dds.dir + "/" + f));
    const auto b = lines_of(read_file(in.dir + "/" + f));
    const std::size_t n = std::min(a.size(), b.size());
    EXPECT_GE(b.size(), mi["steps"].get<std::size_t>() + 1);
    EXPECT_TRUE(std::equal(a.begin(), a.begin() + static_cast<long>(n), b.begin()));
  }
}

// A bad setting is found by the participant's own set-up before anything starts (issue 15:
// check_participant_set_ups), in-process as over DDS: the same line, exit 2, nothing started.
TEST(InprocRun, ABadSettingIsRefusedBeforeAnythingStartsNamingTheParticipantAndTheSetting) {
  const std::vector<std::string> bad = {"plant.model=warp_drive"};
  const PlacedRun dds = run_scenario("bad_model", "cmg_step", false, bad);
  const PlacedRun in = run_scenario("bad_model", "cmg_step", true, bad);
  EXPECT_EQ(in.result.exit_code, 2) << in.result.output;
  EXPECT_EQ(dds.result.exit_code, 2) << dds.result.output;
  EXPECT_EQ(in.result.output, dds.result.output);
  EXPECT_NE(in.result.output.find("--set plant.model: participant 'plant': 'model' unknown CMG "
                                  "model \"warp_drive\""),
            std::string::npos)
      << in.result.output;
  EXPECT_FALSE(fs::exists(in.dir + "/manifest.json"));
  EXPECT_FALSE(fs::exists(dds.dir + "/manifest.json"));
}

TEST(InprocRun, RefusesAScenarioThatPlacesParticipantsOnHosts) {
  const std::string dir = scratch_dir("inproc_hosts");
  const auto r = run_cosim({"run", scenario("cmg_multihost"), "--out", dir, "--inproc"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--inproc"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("hosts"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/manifest.json"));
}

TEST(InprocRun, HelpDocumentsTheFlagAndItExcludesDds) {
  const auto help = run_cosim({"run", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--inproc"), std::string::npos) << help.output;
  const auto both =
      run_cosim({"run", scenario("cmg_step"), "--inproc", "--dds", "fast", "--quiet"});
  EXPECT_EQ(both.exit_code, 2) << both.output;
}

TEST(InprocRun, ASweepOfInprocRunsGivesEachPointsCycloneBytes) {
  const std::string dds = scratch_dir("inproc_sweep_cyclone");
  const std::string in = scratch_dir("inproc_sweep_inproc");
  for (const auto& [dir, vendor] : {std::pair{dds, "cyclone"}, std::pair{in, "inproc"}}) {
    const auto r =
        run_cosim({"sweep", scenario("cmg_initial_state"), "--grid", "sensor.delay_steps=0,3",
                   "--set", "duration=1s", "--dds", vendor, "--jobs", "2", "--out", dir, "--quiet"},
                  300);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  std::set<std::string> points;
  for (const auto& e : fs::directory_iterator(dds + "/runs"))
    if (e.is_directory()) points.insert(e.path().filename());
  ASSERT_EQ(points.size(), 2u);
  for (const auto& p : points) {
    SCOPED_TRACE(p);
    expect_same_recordings(dds + "/runs/" + p, in + "/runs/" + p);
    EXPECT_EQ(read_manifest(in + "/runs/" + p)["placement"], "inproc");
  }
}

TEST(InprocRun, AServiceExecutableRefusesTheInprocTransport) {
  // No other process can reach an in-process bus: a service started with it would wait for
  // an orchestrator it can never see.
  const auto r =
      run_command("env COSIM_DDS=inproc " + bin_dir() + "/cmg_plant --name plant --run x");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cosim run --inproc"), std::string::npos) << r.output;
}

// `cosim bench --inproc`'s floor: with $COSIM_MEASURE_HANDLERS each participant's entry in the
// manifest says what CPU its own handlers took per step (each does some work, none takes a
// second), the report events stay out of the events list, and the recordings do not change.
TEST(InprocRun, MeasuredHandlersGiveEachParticipantsCpuPerStepAndTheSameBytes) {
  const PlacedRun plain = run_scenario("handlers_plain", "cmg_initial_state", true);
  ASSERT_EQ(plain.result.exit_code, 0) << plain.result.output;
  const std::string dir = scratch_dir("inproc_handlers_measured");
  const auto r = run_command("env COSIM_MEASURE_HANDLERS=1 " + bin_dir() + "/cosim run " +
                                 scenario("cmg_initial_state") + " --inproc --quiet --out " + dir,
                             300);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_manifest(dir);
  for (const auto& p : m["participants"]) {
    ASSERT_TRUE(p.contains("handler_cpu_us_per_step")) << p.dump();
    EXPECT_GT(p["handler_cpu_us_per_step"].get<double>(), 0.0) << p.dump();
    EXPECT_LT(p["handler_cpu_us_per_step"].get<double>(), 1e6) << p.dump();
  }
  for (const auto& e : m["events"]) EXPECT_NE(e["kind"], "handler_cpu") << e.dump();
  EXPECT_FALSE(read_manifest(plain.dir)["participants"][0].contains("handler_cpu_us_per_step"));
  expect_same_recordings(plain.dir, dir);
}

TEST(InprocRun, CtrlCIsTheRunsInterruptionNotAParticipantsFailure) {
  // The participants are threads of the process that got the signal: they leave it to their
  // orchestrator, whose failure is the interruption (a participant used to announce it first:
  // "participant 'disturbance' failed: interrupted by a signal").
  const std::string dir = scratch_dir("inproc_sigint");
  const pid_t pid = start_background(
      bin_dir() + "/cosim",
      {"run", scenario("cmg_step"), "--inproc", "--quiet", "--set", "duration=600s", "--out", dir},
      dir + ".log");
  const bool stepping = wait_for_lines(dir + "/plant.state.csv", 200);
  ::kill(pid, SIGINT);
  ASSERT_EQ(wait_exit(pid), 130) << read_file(dir + ".log");
  ASSERT_TRUE(stepping) << read_file(dir + ".log");
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "aborted");
  EXPECT_EQ(m["failure"], "interrupted by signal 2") << m.dump(1);
  EXPECT_GE(m["steps_recorded"].get<long long>(), m["steps"].get<long long>());
}
