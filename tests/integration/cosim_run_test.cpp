// Real multi-process runs over DDS: `cosim run` launches every participant as its own process.
// No test sleeps to wait for DDS: each waits for a process to exit, under a hard timeout.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cosim/core/csv_signal_file.hpp"
#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace cosim::testing;

namespace {

const std::vector<std::string> kDemoSignals = {"plant.state", "plant.saturation", "sensor.measurement",
                                               "controller.command", "disturbance.torque"};

std::string run_demo(const std::string& name, const std::string& dds,
                     std::vector<std::string> extra = {}) {
  const std::string dir = scratch_dir(name);
  std::vector<std::string> args = {"run",    scenario("cmg_step"), "--out", dir, "--dds", dds,
                                   "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cosim(args);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["steps"], 380);
  EXPECT_TRUE(processes_matching(m["run_id"].get<std::string>()).empty())
      << "processes of the run are still alive";
  return dir;
}

void expect_same_recordings(const std::string& a, const std::string& b) {
  for (const auto& s : kDemoSignals) {
    const std::string fa = a + "/" + s + ".csv", fb = b + "/" + s + ".csv";
    const auto r = run_command("cmp '" + fa + "' '" + fb + "'");
    EXPECT_EQ(r.exit_code, 0) << "cmp " << fa << " " << fb << ": " << r.output;
  }
}

// The fields of a CSV row after "step,t,".
std::string fields_of(const std::string& line) {
  const auto first = line.find(',');
  return line.substr(line.find(',', first + 1) + 1);
}

}  // namespace

TEST(CosimRun, DemoRecordingsAreByteIdenticalAcrossVendorsAndRepeats) {
  const std::string cyclone = run_demo("vendor_cyclone", "cyclone");
  const std::string fast = run_demo("vendor_fast", "fast");
  const std::string mixed = run_demo("vendor_mixed", "mixed");
  const std::string again = run_demo("vendor_cyclone_again", "cyclone");
  expect_same_recordings(cyclone, fast);
  expect_same_recordings(cyclone, mixed);
  expect_same_recordings(cyclone, again);
  // The recording has the contract's header and one row per step.
  const auto lines = lines_of(read_file(cyclone + "/plant.state.csv"));
  ASSERT_EQ(lines.size(), 381u);
  EXPECT_EQ(lines[0],
            "step,t,theta_x,theta_x_dot,theta_y,theta_y_dot,theta_z,theta_z_dot,theta1,theta2,"
            "theta3,theta3_dot");
  // The manifest names every participant with its pid, host and vendor.
  const auto m = read_manifest(mixed);
  ASSERT_EQ(m["participants"].size(), 5u);
  EXPECT_EQ(m["participants"][0]["dds"], "cyclone");
  EXPECT_EQ(m["participants"][1]["dds"], "fast");
  for (const auto& p : m["participants"]) {
    EXPECT_GT(p["pid"].get<int>(), 0);
    EXPECT_FALSE(p["host"].get<std::string>().empty());
  }
  // The plant reports the first activation of each actuator limit (section IV-D) as an event.
  bool saturation_event = false;
  for (const auto& e : m["events"]) saturation_event |= e["kind"] == "saturation";
  EXPECT_TRUE(saturation_event) << m["events"].dump();
  EXPECT_GT(m["metrics"]["saturation_events"]["total"].get<int>(), 0);
  // The demo keeps the inner gimbals within +-0.05 rad (section IV-D) and theta_x small.
  EXPECT_LT(m["metrics"]["peak_abs_theta1"].get<double>(), 0.05);
  EXPECT_LT(m["metrics"]["peak_abs_theta2"].get<double>(), 0.05);
  EXPECT_LT(m["metrics"]["max_abs_theta_x"].get<double>(), 1e-5);
}

TEST(CosimRun, SensorDelayShiftsTheMeasurementByExactlyFourSteps) {
  const std::string plain = run_demo("delay_0", "cyclone");
  const std::string delayed = run_demo("delay_4", "cyclone", {"--set", "sensor.delay_steps=4"});
  // The delay changes the closed loop...
  EXPECT_NE(run_command("cmp -s '" + plain + "/plant.state.csv' '" + delayed + "/plant.state.csv'")
                .exit_code,
            0);
  // ...and the measurement is the state shifted by 4 steps (held at step 0 before that).
  const auto state = lines_of(read_file(delayed + "/plant.state.csv"));
  const auto meas = lines_of(read_file(delayed + "/sensor.measurement.csv"));
  ASSERT_EQ(state.size(), meas.size());
  for (std::size_t row = 1; row < meas.size(); ++row) {
    const std::size_t k = row - 1;
    const std::size_t source_row = k >= 4 ? row - 4 : 1;
    ASSERT_EQ(fields_of(meas[row]), fields_of(state[source_row])) << "step " << k;
  }
}

TEST(CosimRun, InitialStateIsDrivenIntoTheCircleAsFastAsTheModelAloneSays) {
  // Same case as the pure closed-loop reference test: (x1, x2) = (7.5e-4 rad, 0), 1 ms steps;
  // the circle of radius 1e-5 rad is entered no later than 1.10 s (minimum 1.077 s).
  const std::string dir = scratch_dir("initial_state");
  const auto r = run_cosim({"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--set",
                            "step=1ms", "--set", "duration=1.5s"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto t = cosim::read_csv_table(dir + "/plant.state.csv");
  double entered = -1;
  for (const auto& row : t.rows)
    if (std::hypot(row[2], row[4]) <= 1e-5) {
      entered = row[1];
      break;
    }
  EXPECT_GT(entered, 0.9);
  EXPECT_LE(entered, 1.10);
}

struct BadInputCase {
  std::string name;
  std::string scenario_text;  // empty: use cmg_step.yaml
  std::vector<std::string> sets;
  std::string expected_place;
  std::string expected_problem;
};

void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

class CosimBadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(CosimBadInput, GivesOneLineErrorNamingPlaceAndProblem) {
  const auto& c = GetParam();
  const std::string dir = scratch_dir("bad_" + c.name);
  std::string file = scenario("cmg_step");
  if (!c.scenario_text.empty()) {
    file = dir + ".yaml";
    std::ofstream(file) << c.scenario_text;
  }
  std::vector<std::string> args = {"run", file, "--out", dir, "--quiet"};
  for (const auto& s : c.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const auto r = run_cosim(args, 60);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const auto lines = lines_of(r.output);
  ASSERT_EQ(lines.size(), 1u) << r.output;
  EXPECT_EQ(lines[0].rfind("error: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(c.expected_place), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find(c.expected_problem), std::string::npos) << lines[0];
  EXPECT_TRUE(processes_matching(dir).empty());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CosimBadInput,
    ::testing::Values(
        BadInputCase{
            "syntax", "name: x\nstep: [5ms\nduration: 1s\n", {}, ".yaml:", "YAML syntax error"},
        BadInputCase{"unknown_service",
                     "",
                     {"controller.service=cmg_time_optimus"},
                     "--set controller.service",
                     "unknown service 'cmg_time_optimus'"},
        BadInputCase{"missing_participant",
                     "",
                     {"plant.inputs.command=ctrl.command"},
                     "--set plant.inputs.command",
                     "'ctrl', which is not a participant"},
        BadInputCase{"negative_step", "", {"step=-5ms"}, "--set step", "cannot be negative"},
        BadInputCase{"algebraic_loop",
                     "name: loop\nstep: 5ms\nduration: 1s\nparticipants:\n"
                     "  act_a:\n    service: cmg_actuator\n    inputs: {command: act_b.command}\n"
                     "  act_b:\n    service: cmg_actuator\n    inputs: {command: act_a.command}\n",
                     {},
                     ".yaml:5:3",
                     "algebraic loop: act_a -> act_b -> act_a"}),
    [](const auto& test_info) { return test_info.param.name; });

TEST(CosimRun, ParticipantThatFailsAtStartAbortsTheRunNamingIt) {
  const std::string dir = scratch_dir("plant_fails");
  const auto r = run_cosim(
      {"run", scenario("cmg_step"), "--out", dir, "--quiet", "--set", "plant.model=warp_drive"});
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("participant 'plant'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--set plant.model"), std::string::npos) << r.output;
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "aborted");
  EXPECT_TRUE(processes_matching(m["run_id"].get<std::string>()).empty());
}

TEST(CosimOrchestrate, ParticipantsStartedByHandRunTheScenario) {
  // `cosim orchestrate` launches nothing: start the orchestrator and each participant here.
  const std::string dir = scratch_dir("orchestrate");
  const std::string run_id = "it_orch_" + std::to_string(::getpid());
  std::string cmd = bin_dir() + "/cosim orchestrate '" + scenario("cmg_initial_state") +
                    "' --quiet --out '" + dir + "' --run " + run_id + " --set duration=0.5s & ";
  for (const auto& [name, exe] :
       std::vector<std::pair<std::string, std::string>>{{"plant", "cmg_plant"},
                                                        {"sensor", "cmg_sensor"},
                                                        {"controller", "cmg_time_optimal"},
                                                        {"recorder", "cosim_recorder"}})
    cmd += bin_dir() + "/" + exe + " --name " + name + " --run " + run_id + " --dds fast > '" +
           dir + "." + name + ".log' 2>&1 & ";
  cmd += "wait\n";
  std::ofstream(dir + ".sh") << cmd;
  const auto r = run_command("bash '" + dir + ".sh'", 120);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["steps"], 100);
  EXPECT_EQ(lines_of(read_file(dir + "/plant.state.csv")).size(), 101u);
  EXPECT_TRUE(processes_matching(run_id).empty());
}

TEST(CosimRun, StepThatFailsInsideAParticipantAbortsWithTheReasonAndKeepsTheRecording) {
  // One CVODE step per 5 ms step is far too few: the plant's integrator fails in step 0.
  const std::string dir = scratch_dir("cvode_fails");
  const auto r = run_cosim({"run", scenario("cmg_step"), "--out", dir, "--quiet", "--set",
                            "plant.cvode.max_steps=1"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("participant 'plant' failed at step 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.output;
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "aborted");
  EXPECT_EQ(m["steps"], 0);
  ASSERT_FALSE(m["events"].empty());
  EXPECT_EQ(m["events"][0]["kind"], "fault");
  EXPECT_TRUE(fs::exists(dir + "/plant.state.csv"));
  EXPECT_TRUE(processes_matching(m["run_id"].get<std::string>()).empty());
}

namespace {

// Children of `parent` whose command line starts with `exe_path`.
std::vector<int> children_running(int parent, const std::string& exe_path) {
  std::vector<int> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string pid, comm, state;
    int ppid = 0;
    stat >> pid >> comm >> state >> ppid;
    if (ppid != parent) continue;
    std::ifstream cmd(e.path() / "cmdline");
    std::string first;
    std::getline(cmd, first, '\0');
    if (first == exe_path) out.push_back(std::stoi(name));
  }
  return out;
}

}  // namespace

TEST(CosimRun, ParticipantKilledMidRunEndsTheRunAbortedKeepingEveryCompletedStep) {
  const std::string dir = scratch_dir("killed");
  const std::string cosim = bin_dir() + "/cosim";
  const std::string sc = scenario("cmg_initial_state");
  const std::string out_log = dir + ".log";
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = ::open(out_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execl(cosim.c_str(), cosim.c_str(), "run", sc.c_str(), "--out", dir.c_str(), "--quiet",
          "--set", "duration=600s", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait (on a condition, with a deadline) until the run has recorded a few hundred steps.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::vector<int> controller;
  while (std::chrono::steady_clock::now() < deadline) {
    controller = children_running(pid, bin_dir() + "/cmg_time_optimal");
    std::ifstream csv(dir + "/plant.state.csv");
    const auto rows = std::count(std::istreambuf_iterator<char>(csv),
                                 std::istreambuf_iterator<char>(), '\n');
    if (!controller.empty() && rows > 300) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(controller.size(), 1u) << "controller process not found";
  ::kill(controller[0], SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << read_file(out_log);
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "aborted");
  EXPECT_NE(m["failure"].get<std::string>().find("participant 'controller'"), std::string::npos);
  EXPECT_NE(m["failure"].get<std::string>().find("killed by signal 9"), std::string::npos);
  // Every completed step is on disk: one row per completed step (plus the header).
  const auto steps = m["steps"].get<std::size_t>();
  EXPECT_GE(lines_of(read_file(dir + "/plant.state.csv")).size(), steps + 1);
  EXPECT_TRUE(processes_matching(m["run_id"].get<std::string>()).empty());
}

TEST(CosimOrchestrate, MissingParticipantsAreNamedWhenTheJoinTimesOut) {
  // Nobody is started by hand: after the join timeout the orchestrator names who is missing.
  const std::string dir = scratch_dir("join_timeout");
  const auto r = run_cosim({"orchestrate", scenario("cmg_initial_state"), "--out", dir, "--quiet",
                            "--join-timeout", "2", "--run", "it_nobody_" + std::to_string(::getpid())},
                           60);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("plant (never joined)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("controller (never joined)"), std::string::npos) << r.output;
  EXPECT_EQ(read_manifest(dir)["status"], "aborted");
}
