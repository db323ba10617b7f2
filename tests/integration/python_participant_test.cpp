// Python participants (issue 15): a `service: python` controller, run by `cosim run` as its own
// process through the `cosim` module, in the places a C++ law takes: the active controller, a
// standby swapped in live and back, and the standby a killed C++ controller fails over to. The
// Python law (cmg_time_optimal.py) does the C++ law's floating-point operations in the same
// order, so every recording is byte-identical to the C++ run's.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <thread>

#include "run_helpers.hpp"

using namespace cosim::testing;

namespace {

std::string run_scenario(const std::string& name, const std::string& dir_name,
                         const std::vector<std::string>& sets = {},
                         const std::string& dds = "cyclone") {
  const std::string dir = scratch_dir(dir_name);
  std::vector<std::string> args = {"run", scenario(name), "--out", dir, "--quiet", "--dds", dds};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  const auto r = run_cosim(args, 300);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

// The C++ law's run, once per set of overrides.
const std::string& cpp_reference(const std::vector<std::string>& sets = {}) {
  static std::map<std::vector<std::string>, std::string> done;
  auto it = done.find(sets);
  if (it != done.end()) return it->second;
  return done[sets] =
             run_scenario("cmg_initial_state", "py_ref_" + std::to_string(done.size()), sets);
}

// A recording's rows without the column `shadow` (last; only a role with several instances
// has it: it says whether the row's instance was a standby then): the values alone.
std::vector<std::string> values_of(const std::string& csv) {
  std::vector<std::string> out = lines_of(read_file(csv));
  if (out.empty() || !out[0].ends_with(",shadow")) return out;
  for (auto& line : out) line = line.substr(0, line.rfind(','));
  return out;
}

}  // namespace

// On each vendor, and mixed (the python participant on Cyclone, its neighbours on Fast DDS).
TEST(PythonParticipant, PythonTimeOptimalLawRecordsTheCppLawsBytes) {
  const std::string& ref = cpp_reference();
  for (const std::string dds : {"cyclone", "fast", "mixed"}) {
    const std::string dir = run_scenario("cmg_python_controller", "py_controller_" + dds, {}, dds);
    for (const char* f : {"plant.state.csv", "plant.saturation.csv", "sensor.measurement.csv",
                          "controller.command.csv"})
      expect_same_file(dir + "/" + f, ref + "/" + f);
    const auto m = read_manifest(dir);
    EXPECT_EQ(m["status"], "completed") << dds;
    EXPECT_EQ(m["steps"], 600) << dds;
    EXPECT_TRUE(processes_matching(m["run_id"].get<std::string>()).empty()) << dds;
  }
}

TEST(PythonParticipant, LiveSwapFromTheCppLawToThePythonLawAndBackIsByteIdentical) {
  const std::string& ref = cpp_reference();
  const std::string dir = run_scenario("cmg_python_swap", "py_swap");
  expect_same_file(dir + "/plant.state.csv", ref + "/plant.state.csv");
  expect_same_file(dir + "/plant.saturation.csv", ref + "/plant.saturation.csv");
  const auto m = read_manifest(dir);
  const auto swaps = events_of_kind(m, "swap");
  ASSERT_EQ(swaps.size(), 2u) << m["events"].dump(1);
  EXPECT_EQ(swaps[0]["step"], 200);
  EXPECT_EQ(swaps[0]["from"], "controller");
  EXPECT_EQ(swaps[0]["to"], "controller_py");
  EXPECT_EQ(swaps[1]["step"], 400);
  EXPECT_EQ(swaps[1]["from"], "controller_py");
  EXPECT_EQ(swaps[1]["to"], "controller");
  // Each instance computed every step (the standby in shadow) and the same bits as the
  // unswapped C++ law; `shadow` says which one the plant took.
  const auto reference = values_of(ref + "/controller.command.csv");
  EXPECT_EQ(values_of(dir + "/controller.command.csv"), reference);
  EXPECT_EQ(values_of(dir + "/controller_py.command.csv"), reference);
  const auto cpp = shadow_column(dir + "/controller.command.csv");
  const auto py = shadow_column(dir + "/controller_py.command.csv");
  ASSERT_EQ(cpp.size(), 600u);
  ASSERT_EQ(py.size(), 600u);
  for (std::size_t k = 0; k < 600; ++k) {
    const bool python_active = k >= 200 && k < 400;
    EXPECT_EQ(py[k], python_active ? 0 : 1) << "controller_py, step " << k;
    EXPECT_EQ(cpp[k], python_active ? 1 : 0) << "controller, step " << k;
  }
}

TEST(PythonParticipant, Kill9OfTheCppControllerFailsOverToThePythonStandbyByteIdentical) {
  const std::vector<std::string> sets = {"duration=20s"};
  const std::string& ref = cpp_reference(sets);
  std::random_device rd;
  const std::size_t kill_after = 100 + rd() % 2900;  // somewhere in the first 15 s of 20
  const std::string dir = scratch_dir("py_failover");
  const pid_t pid = start_background(bin_dir() + "/cosim",
                                     {"run", scenario("cmg_python_swap"), "--out", dir, "--quiet",
                                      "--set", "swaps=[]", "--set", sets[0]},
                                     dir + ".log");
  // Only this run's own controller: found by its run id, killed by its pid.
  const std::string run_id = wait_for_run_id(dir);
  ASSERT_FALSE(run_id.empty()) << read_file(dir + ".log");
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", kill_after)) << read_file(dir + ".log");
  const auto victims = processes_matching("--name controller --run " + run_id);
  ASSERT_EQ(victims.size(), 1u);
  ::kill(victims.front(), SIGKILL);
  EXPECT_EQ(wait_exit(pid), 0) << read_file(dir + ".log");
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  const auto fo = events_of_kind(m, "failover");
  ASSERT_EQ(fo.size(), 1u) << m["events"].dump(1);
  EXPECT_EQ(fo[0]["from"], "controller");
  EXPECT_EQ(fo[0]["to"], "controller_py");
  EXPECT_NE(fo[0]["detail"].get<std::string>().find("killed by signal 9"), std::string::npos);
  expect_same_file(dir + "/plant.state.csv", ref + "/plant.state.csv");
  EXPECT_EQ(values_of(dir + "/controller_py.command.csv"),
            values_of(ref + "/controller.command.csv"))
      << "killed after " << kill_after << " rows, failover at step " << fo[0]["step"];
}

TEST(PythonParticipant, AReplayOfThePythonControllerAsItselfReproducesItsOutputs) {
  // Its script is relative to the scenario's file: replay.yaml, written in --out, names it by
  // its absolute path (it could not be read from there before).
  const std::string dir = run_scenario("cmg_python_controller", "py_for_replay");
  const auto r = run_cosim(
      {"replay", dir, "--replace", "controller=python", "--out", scratch_dir("py_replayed")}, 300);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no departure: controller reproduces its recorded outputs"),
            std::string::npos)
      << r.output;
}

TEST(PythonParticipant, APythonExceptionFailsTheStepWithThePythonMessage) {
  const std::string dir = scratch_dir("py_raise");
  const auto r =
      run_cosim({"run", scenario("cmg_python_controller"), "--out", dir, "--quiet", "--set",
                 "controller.script=" + source_dir() + "/tests/integration/python/fail_at_step.py",
                 "--set", "controller.settings.fail_at=7"});
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ValueError: the law gave up at step 7"), std::string::npos) << r.output;
  EXPECT_TRUE(processes_matching(read_manifest(dir)["run_id"].get<std::string>()).empty());
}

TEST(PythonParticipant, ValidateRefusesAMissingScriptAnUnknownTypeAndBadKeys) {
  const std::string file = scenario("cmg_python_controller");
  EXPECT_EQ(run_cosim({"validate", file}).exit_code, 0);
  struct Case {
    std::string set, expect;
  };
  for (const Case& c : std::vector<Case>{
           {"controller.script=no_such_law.py", "'script' cannot read"},
           {"controller.outputs.command=CmgCommandz", "'command' unknown data type 'CmgCommandz'"},
           {"controller.settings=7", "'settings' must be a mapping of key: value"},
           {"controller.feedthrough=[command]", "'feedthrough' names 'command'"}}) {
    const auto r = run_cosim({"validate", file, "--set", c.set});
    EXPECT_EQ(r.exit_code, 2) << c.set << ": " << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.set << ": " << r.output;
    EXPECT_EQ(lines_of(r.output).size(), 1u) << r.output;
  }
}

TEST(PythonParticipant, InprocRefusesAPythonParticipantInOneLine) {
  const std::string dir = scratch_dir("py_inproc");
  const auto r =
      run_cosim({"run", scenario("cmg_python_controller"), "--out", dir, "--quiet", "--inproc"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'controller' is a python participant"), std::string::npos) << r.output;
}

// `cosim orchestrate` prints each participant's command line, the python one with its
// interpreter, script and PYTHONPATH: started as printed (by a shell), they make the same run.
TEST(PythonParticipant, ThePrintedCommandLinesStartTheRunByHand) {
  const std::string& ref = cpp_reference();
  const std::string dir = scratch_dir("py_by_hand");
  const std::string run_id = "pyhand_" + std::to_string(::getpid());
  const pid_t orchestrator = start_background(
      bin_dir() + "/cosim",
      {"orchestrate", scenario("cmg_python_controller"), "--run", run_id, "--out", dir, "--quiet"},
      dir + ".log");
  std::vector<std::string> lines;
  for (int i = 0; i < 300 && lines.size() < 6; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    lines = lines_of(read_file(dir + ".log"));
  }
  ASSERT_GE(lines.size(), 6u) << read_file(dir + ".log");
  EXPECT_NE(lines[4].find("PYTHONPATH="), std::string::npos) << lines[4];
  EXPECT_NE(lines[4].find("/cmg_time_optimal.py --name controller --run " + run_id),
            std::string::npos)
      << lines[4];
  std::vector<pid_t> participants;
  for (std::size_t i = 2; i < 6; ++i)
    participants.push_back(start_background(
        "/bin/sh", {"-c", "PATH='" + bin_dir() + "':$PATH; export PATH; " + lines[i]},
        dir + ".participant" + std::to_string(i) + ".log"));
  EXPECT_EQ(wait_exit(orchestrator), 0) << read_file(dir + ".log");
  for (const pid_t pid : participants) EXPECT_EQ(wait_exit(pid), 0);
  expect_same_file(dir + "/plant.state.csv", ref + "/plant.state.csv");
  expect_same_file(dir + "/controller.command.csv", ref + "/controller.command.csv");
}
