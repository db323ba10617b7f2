// Real multi-process runs over DDS: `cosim run` launches every participant as its own process.
// No test sleeps to wait for DDS: each waits for a process to exit, under a hard timeout.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "cosim/core/csv_signal_file.hpp"
#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace cosim::testing;

namespace {

const std::vector<std::string> kDemoSignals = {"plant.state", "plant.saturation",
                                               "sensor.measurement", "controller.command",
                                               "disturbance.torque"};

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
        BadInputCase{"cvode_tolerance",
                     "",
                     {"plant.cvode.rtol=-1"},
                     "--set plant.cvode.rtol",
                     "'rtol' must be > 0"},
        BadInputCase{"empty_set_value",
                     "",
                     {"sensor.delay_steps="},
                     "--set sensor.delay_steps",
                     "no value after '='"},
        BadInputCase{"algebraic_loop",
                     "name: loop\nstep: 5ms\nduration: 1s\nparticipants:\n"
                     "  act_a:\n    service: cmg_actuator\n    inputs: {command: act_b.command}\n"
                     "  act_b:\n    service: cmg_actuator\n    inputs: {command: act_a.command}\n",
                     {},
                     ".yaml:5:3",
                     "algebraic loop: act_a -> act_b -> act_a"}),
    [](const auto& test_info) { return test_info.param.name; });

// Whatever `cosim run` refuses, `cosim validate` refuses first, with the same one line and exit
// 2, and the run starts nothing (issue 17, defects 6 and 7). FILE in `expected` stands for the
// scenario file's path.
struct RefusedCase {
  std::string name;
  std::string base;                              // a shipped scenario
  std::function<std::string(std::string)> edit;  // of its text; nullptr: the file as is
  std::vector<std::string> sets;
  std::function<std::string(const std::string&)> expected;  // of the (edited) text
};

void PrintTo(const RefusedCase& c, std::ostream* os) { *os << c.name; }

class CosimValidateRefusesFirst : public ::testing::TestWithParam<RefusedCase> {};

TEST_P(CosimValidateRefusesFirst, WithTheSameOneLineAsRun) {
  const auto& c = GetParam();
  const std::string dir = scratch_dir("refused_" + c.name);
  std::string file = scenario(c.base);
  std::string text = read_file(file);
  if (c.edit) {
    text = c.edit(text);
    file = dir + ".yaml";
    std::ofstream(file, std::ios::binary) << text;
  }
  std::string expected = "error: " + c.expected(text);
  for (auto at = expected.find("FILE"); at != std::string::npos; at = expected.find("FILE"))
    expected.replace(at, 4, file);
  std::vector<std::string> validate = {"validate", file};
  std::vector<std::string> run = {"run", file, "--out", dir, "--quiet"};
  for (const auto& s : c.sets) {
    for (auto* args : {&validate, &run}) {
      args->push_back("--set");
      args->push_back(s);
    }
  }
  for (const auto& args : {validate, run}) {
    const auto r = run_cosim(args, 60);
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.output;
    EXPECT_EQ(r.output, expected + "\n") << args[0];
  }
  EXPECT_FALSE(fs::exists(dir)) << "the refused run created its directory";
}

std::string utf16le_with_bom(const std::string& text) {
  std::string out = "\xFF\xFE";
  for (const char c : text) out += std::string{c, '\0'};
  return out;
}

std::string with_disturbances(const std::string& text, int count) {
  std::string out = text;
  const std::string at = "participants:\n";
  std::string extra;
  for (int i = 0; i < count; ++i)
    extra += "  d" + std::to_string(i) + ": {service: cmg_disturbance, preset: step25}\n";
  return out.insert(out.find(at) + at.size(), extra);
}

int line_count(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CosimValidateRefusesFirst,
    ::testing::Values(
        RefusedCase{"name_too_long_for_the_run_id",
                    "cmg_step",
                    nullptr,
                    {"name=" + std::string(50, 'n')},
                    [](const std::string&) {
                      return "--set name: scenario name '" + std::string(50, 'n') +
                             "' has 50 characters: a scenario name is 1-47 letters, digits or "
                             "'_' (it starts the run id NAME_PID_RANDOM, which must fit in 64 "
                             "characters)";
                    }},
        RefusedCase{"wildcard_name",
                    "cmg_step",
                    [](std::string text) {
                      return text.replace(text.find("name: cmg_step"), 14, "name: '*'");
                    },
                    {},
                    [](const std::string&) {
                      return std::string(
                          "FILE:5:7: scenario name '*' contains '*': a scenario "
                          "name is 1-47 letters, digits or '_' (it starts the run "
                          "id NAME_PID_RANDOM, which must fit in 64 characters)");
                    }},
        RefusedCase{"role_over_the_idl_bound",
                    "cmg_step",
                    nullptr,
                    {"controller.role=" + std::string(64, 'r')},
                    [](const std::string&) {
                      return "--set controller.role: participant 'controller': role '" +
                             std::string(64, 'r') +
                             "' has 64 characters: a role is 1-63 letters, digits or '_'";
                    }},
        RefusedCase{"more_participants_than_the_roster",
                    "cmg_step",
                    [](const std::string& text) { return with_disturbances(text, 252); },
                    {},
                    [](const std::string&) {
                      // cmg_step's 5 after d0..d251: the 257th is its recorder, line 26 + 252.
                      return std::string(
                          "FILE:278:3: participant 'recorder' is number 257 of "
                          "257: a run has at most 256 participants (the roster's "
                          "bound)");
                    }},
        RefusedCase{"utf16",
                    "cmg_step",
                    utf16le_with_bom,
                    {},
                    [](const std::string&) {
                      return std::string(
                          "FILE:1:1: not UTF-8: the file starts with a UTF-16 "
                          "byte order mark (convert it, e.g. iconv -f UTF-16 -t "
                          "UTF-8)");
                    }},
        RefusedCase{"non_scalar_name_set",
                    "cmg_swap",
                    nullptr,
                    {"name=[a]"},
                    [](const std::string&) {
                      return std::string("--set name: name: must be a plain name such as cmg_step");
                    }},
        RefusedCase{"non_scalar_key",
                    "cmg_step",
                    [](const std::string& text) { return "[a]: 1\n" + text; },
                    {},
                    [](const std::string&) {
                      return std::string("FILE:1:1: a mapping key must be a name, not a list");
                    }},
        RefusedCase{"duplicate_key",
                    "cmg_step",
                    [](const std::string& text) { return "step: 1ms\n" + text; },
                    {},
                    [](const std::string&) {
                      return std::string(
                          "FILE:8:1: duplicate key 'step' (first at line 1): YAML "
                          "would keep only one of them");
                    }},
        // Issue 15: every participant's settings are checked by its own set-up before
        // anything starts (check_participant_set_ups), with the line the participant prints.
        RefusedCase{"unknown_plant_model",
                    "cmg_initial_state",
                    nullptr,
                    {"plant.model=warp_drive"},
                    [](const std::string&) {
                      return std::string(
                          "--set plant.model: participant 'plant': 'model' unknown CMG model "
                          "\"warp_drive\" (known: simplified, nonlinear, gimbal_inertia)");
                    }},
        RefusedCase{"delay_steps_with_a_unit",
                    "cmg_initial_state",
                    nullptr,
                    {"sensor.delay_steps=10ms"},
                    [](const std::string&) {
                      return std::string(
                          "--set sensor.delay_steps: participant 'sensor': 'delay_steps' must "
                          "be an integer, got '10ms'");
                    }},
        RefusedCase{"noise_that_is_no_number",
                    "cmg_initial_state",
                    nullptr,
                    {"sensor.noise_std=abc"},
                    [](const std::string&) {
                      return std::string(
                          "--set sensor.noise_std: participant 'sensor': 'noise_std' must be a "
                          "number, got 'abc'");
                    }},
        RefusedCase{"law_gain_out_of_range",
                    "cmg_initial_state",
                    nullptr,
                    {"controller.alpha=-1"},
                    [](const std::string&) {
                      return std::string(
                          "--set controller.alpha: participant 'controller': 'alpha' must be > 0 "
                          "(rad/s)");
                    }},
        RefusedCase{"second_document",
                    "cmg_step",
                    [](const std::string& text) { return text + "---\nname: other\n"; },
                    {},
                    [](const std::string& text) {
                      return "FILE:" + std::to_string(line_count(text) - 1) +
                             ":1: a second YAML document: a scenario is one document (remove the "
                             "'---' and what follows, or merge it into the first)";
                    }}),
    [](const auto& test_info) { return test_info.param.name; });

TEST(CosimRun, LongestScenarioNameRunsAndItsRunIdFitsTheIdlBound) {
  // Before: a 50-character name validated, then `run` exited 1 without a manifest.
  const std::string name(47, 'n');
  const auto v = run_cosim({"validate", scenario("cmg_initial_state"), "--set", "name=" + name});
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_EQ(v.output.rfind(name + ": ok:", 0), 0u) << v.output;
  const std::string dir = scratch_dir("longest_name");
  const auto r = run_cosim({"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--set",
                            "name=" + name, "--set", "duration=0.1s"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  const std::string run_id = m["run_id"];
  EXPECT_EQ(run_id.rfind(name + "_", 0), 0u) << run_id;
  EXPECT_LE(run_id.size(), 64u) << run_id;
}

// Command-line errors of `cosim` and of every service executable: exit 2 and one line (CLI11
// alone exits 104-109 with two lines); --help still exits 0 (issue 17, defect 10).
struct CommandLineCase {
  std::string name;
  std::string command;   // BIN/ is the build's bin directory
  std::string expected;  // the whole output, one line
};

void PrintTo(const CommandLineCase& c, std::ostream* os) { *os << c.name; }

class CommandLineError : public ::testing::TestWithParam<CommandLineCase> {};

TEST_P(CommandLineError, ExitsTwoWithOneLine) {
  std::string command = GetParam().command;
  for (auto at = command.find("BIN/"); at != std::string::npos; at = command.find("BIN/"))
    command.replace(at, 4, bin_dir() + "/");
  for (auto at = command.find("SCENARIO"); at != std::string::npos; at = command.find("SCENARIO"))
    command.replace(at, 8, scenario("cmg_step"));
  const auto r = run_command(command, 60);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, GetParam().expected + "\n");
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CommandLineError,
    ::testing::Values(
        CommandLineCase{"cosim_without_subcommand", "BIN/cosim",
                        "error: A subcommand is required (see cosim --help)"},
        CommandLineCase{
            "cosim_unknown_subcommand", "BIN/cosim frobnicate",
            "error: 'frobnicate' is not a command (commands: run orchestrate validate "
            "services bench swap inspect echo sweep latency study plot replay kill pki) (see "
            "cosim --help)"},
        CommandLineCase{"run_without_scenario", "BIN/cosim run",
                        "error: scenario is required (see cosim run --help)"},
        CommandLineCase{"run_unknown_option", "BIN/cosim run SCENARIO --bogus",
                        "error: The following argument was not expected: --bogus (see cosim run "
                        "--help)"},
        CommandLineCase{"run_bad_vendor", "BIN/cosim run SCENARIO --dds warp",
                        "error: --dds: warp not in {fast,cyclone,mixed} (see cosim run --help)"},
        CommandLineCase{"bench_steps_not_a_number", "BIN/cosim bench --steps many",
                        "error: Could not convert: --steps = many (see cosim bench --help)"},
        CommandLineCase{"swap_without_to", "BIN/cosim swap runs/x",
                        "error: --to is required (see cosim swap --help)"},
        CommandLineCase{"service_unknown_option", "BIN/cmg_plant --name plant --run r --bogus",
                        "error: The following argument was not expected: --bogus (see cmg_plant "
                        "--help)"},
        CommandLineCase{"service_without_name", "BIN/cmg_time_optimal --run r",
                        "error: --name is required (see cmg_time_optimal --help)"},
        CommandLineCase{"service_bad_vendor", "BIN/cosim_recorder --name r --run r --dds warp",
                        "error: --dds: warp not in {fast,cyclone} (see cosim_recorder --help)"},
        CommandLineCase{"service_bad_vendor_from_environment",
                        "env COSIM_DDS=warp BIN/cmg_sensor --name s --run r",
                        "error: --dds / $COSIM_DDS: unknown DDS vendor 'warp' (expected fast or "
                        "cyclone)"}),
    [](const auto& test_info) { return test_info.param.name; });

TEST(CommandLine, HelpStillExitsZero) {
  for (const std::string command : {"cosim --help", "cosim run --help", "cosim validate --help",
                                    "cmg_plant --help", "cosim_recorder --help"}) {
    const auto r = run_command(bin_dir() + "/" + command, 60);
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.output;
    EXPECT_NE(r.output.find("Usage:"), std::string::npos) << command << ": " << r.output;
  }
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
  const auto r = run_cosim(
      {"run", scenario("cmg_step"), "--out", dir, "--quiet", "--set", "plant.cvode.max_steps=1"});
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
    execl(cosim.c_str(), cosim.c_str(), "run", sc.c_str(), "--out", dir.c_str(), "--quiet", "--set",
          "duration=600s", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait (on a condition, with a deadline) until the run has recorded a few hundred steps.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::vector<int> controller;
  while (std::chrono::steady_clock::now() < deadline) {
    controller = children_running(pid, bin_dir() + "/cmg_time_optimal");
    std::ifstream csv(dir + "/plant.state.csv");
    const auto rows =
        std::count(std::istreambuf_iterator<char>(csv), std::istreambuf_iterator<char>(), '\n');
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
  const auto r =
      run_cosim({"orchestrate", scenario("cmg_initial_state"), "--out", dir, "--quiet",
                 "--join-timeout", "2", "--run", "it_nobody_" + std::to_string(::getpid())},
                60);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("plant (never joined)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("controller (never joined)"), std::string::npos) << r.output;
  EXPECT_EQ(read_manifest(dir)["status"], "aborted");
}

// --pace (issue 13): grants are held to k h / FACTOR of wall-clock time. The bytes do not
// change; the run cannot be faster than its pace (the last step's grant is released at
// 199 x 5 ms / FACTOR: a lower bound by construction, not a timing assumption); late steps are
// counted in the manifest.
TEST(CosimRun, APacedRunKeepsItsBytesAndIsNeverFasterThanItsPace) {
  const std::string free_run = scratch_dir("paced_free"), paced = scratch_dir("paced_1x"),
                    quick = scratch_dir("paced_4x");
  ASSERT_EQ(run_cosim({"run", scenario("cmg_initial_state"), "--quiet", "--set", "duration=1s",
                       "--out", free_run})
                .exit_code,
            0);
  for (const auto& [dir, factor, floor_s] : {std::tuple{paced, "1", 0.995}, {quick, "4", 0.2487}}) {
    const auto r = run_cosim({"run", scenario("cmg_initial_state"), "--quiet", "--set",
                              "duration=1s", "--pace", factor, "--out", dir});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("x real time: "), std::string::npos) << r.output;
    EXPECT_EQ(read_file(dir + "/plant.state.csv"), read_file(free_run + "/plant.state.csv"));
    const auto m = read_manifest(dir);
    EXPECT_EQ(m["pace"]["factor"].get<double>(), std::stod(factor));
    EXPECT_GE(m["wall_s"].get<double>(), floor_s);
    EXPECT_GE(m["pace"]["deadline_misses"].get<int>(), 0);
  }
  const auto bad = run_cosim({"run", scenario("cmg_initial_state"), "--pace", "0"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--pace: must be a positive number"), std::string::npos) << bad.output;
}
