// FMI 2.0 FMUs as participants (issue 15) through real `cosim` processes: the CMG plant built
// as a co-simulation FMU (build/fmu/cmg_plant.fmu, the project's model code behind the fmi2 C
// API) in place of cmg_plant gives the same bytes, with whole steps and with sub-step schedules
// (an actuator delay that switches the command inside a step, a sensor delay that samples the
// state inside a step). And `cosim validate` refuses a missing FMU naming `fmu`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "run_helpers.hpp"

using namespace cosim::testing;

namespace {

void run_ok(const std::string& yaml, const std::string& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"run", yaml, "--out", dir, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cosim(args, 300);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_manifest(dir)["status"], "completed") << r.output;
}

void expect_same_recording(const std::string& a, const std::string& b) {
  for (const char* f : {"plant.state.csv", "sensor.measurement.csv", "controller.command.csv"})
    expect_same_file(a + "/" + f, b + "/" + f);
}

// The CMG initial-state case with a delayed actuator between the law and the plant, its plant
// native or the FMU: `plant_yaml` is the plant's mapping.
std::string actuator_scenario(const std::string& dir, const std::string& plant_yaml) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/scenario.yaml";
  std::ofstream(path) << "name: cmg_actuator_delay\nstep: 5ms\nduration: 2s\nseed: 1\n"
                         "participants:\n  plant:\n"
                      << plant_yaml
                      << "    inputs: {command: actuator.command}\n"
                         "  actuator:\n    service: cmg_actuator\n    delay: 2.5ms\n"
                         "    inputs: {command: controller.command}\n"
                         "  sensor:\n    service: cmg_sensor\n    inputs: {state: plant.state}\n"
                         "  controller:\n    service: cmg_time_optimal\n"
                         "    inputs: {measurement: sensor.measurement}\n"
                         "  recorder:\n    service: recorder\n";
  return path;
}

TEST(FmuPlant, SameBytesAsTheNativePlant) {
  const std::string native = scratch_dir("fmu_plant_native");
  const std::string fmu = scratch_dir("fmu_plant_fmu");
  run_ok(scenario("cmg_initial_state"), native);
  run_ok(scenario("cmg_fmu_plant"), fmu);
  expect_same_recording(native, fmu);
}

// Every participant a thread of `cosim` (the FMU dlopened into it): the same bytes again.
TEST(FmuPlant, SameBytesInProcess) {
  const std::string native = scratch_dir("fmu_plant_inproc_native");
  const std::string fmu = scratch_dir("fmu_plant_inproc_fmu");
  run_ok(scenario("cmg_initial_state"), native, {"--set", "duration=1s"});
  run_ok(scenario("cmg_fmu_plant"), fmu, {"--inproc", "--set", "duration=1s"});
  expect_same_recording(native, fmu);
}

// An FMU call that fails ends the run in one line naming the call, its status and the FMU's
// message (here fmi2ExitInitializationMode refusing an unknown model index).
TEST(FmuPlant, FailingFmuCallIsNamed) {
  const std::string dir = scratch_dir("fmu_plant_bad_model");
  const auto r = run_cosim({"run", scenario("cmg_fmu_plant"), "--out", dir, "--quiet", "--set",
                            "plant.parameters.model=7"});
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fmi2ExitInitializationMode returned fmi2Error: "
                          "model must be 0, 1 or 2"),
            std::string::npos)
      << r.output;
}

// A 7.5 ms sensor delay at a 5 ms step: the sensor asks for x(t_k - 2.5 ms), so the plant cuts
// each step at its middle and sends that state as a second part (one doStep per half step).
TEST(FmuPlant, SameBytesWithASubStepSensorSample) {
  const std::string native = scratch_dir("fmu_plant_sensor_native");
  const std::string fmu = scratch_dir("fmu_plant_sensor_fmu");
  const std::vector<std::string> delay = {
      "--set", "sensor.delay=7.5ms", "--set", "sensor.delay_steps=null", "--set", "duration=2s"};
  run_ok(scenario("cmg_initial_state"), native, delay);
  run_ok(scenario("cmg_fmu_plant"), fmu, delay);
  expect_same_recording(native, fmu);
}

// A 2.5 ms actuator delay: the command of step k arrives in two parts (the previous command
// over [t_k, t_k + 2.5 ms), the new one after), one doStep per part.
TEST(FmuPlant, SameBytesWithSubStepCommandParts) {
  const std::string native = scratch_dir("fmu_plant_actuator_native");
  const std::string fmu = scratch_dir("fmu_plant_actuator_fmu");
  run_ok(
      actuator_scenario(native, "    service: cmg_plant\n    initial_state: {theta_x: 7.5e-4}\n"),
      native + "/run");
  run_ok(actuator_scenario(fmu,
                           "    service: fmu\n    fmu: cmg_plant.fmu\n"
                           "    outputs: {state: CmgState}\n"
                           "    parameters: {initial_state.theta_x: 7.5e-4}\n"),
         fmu + "/run");
  expect_same_recording(native + "/run", fmu + "/run");
  expect_same_file(native + "/run/actuator.command.csv", fmu + "/run/actuator.command.csv");
}

// The demo (cmg_step: a 25 ft-lb step disturbance) with the FMU as the plant: the disturbance
// input mapped to m_x, m_y, m_z, the same bytes as cmg_plant's.
TEST(FmuPlant, SameBytesWithTheDisturbanceWired) {
  const std::string native = scratch_dir("fmu_plant_step_native");
  const std::string fmu = scratch_dir("fmu_plant_step_fmu");
  run_ok(scenario("cmg_step"), native);
  std::filesystem::create_directories(fmu);
  const std::string yaml = fmu + "/cmg_step_fmu.yaml";
  std::ofstream(yaml) << "name: cmg_step_fmu\nstep: 5ms\nduration: 1.9s\nseed: 1\n"
                         "participants:\n"
                         "  plant:\n    service: fmu\n    fmu: cmg_plant.fmu\n"
                         "    outputs: {state: CmgState}\n"
                         "    inputs: {command: controller.command, disturbance: "
                         "disturbance.torque}\n"
                         "  sensor:\n    service: cmg_sensor\n    inputs: {state: plant.state}\n"
                         "  controller:\n    service: cmg_time_optimal\n"
                         "    inputs: {measurement: sensor.measurement}\n"
                         "  disturbance:\n    service: cmg_disturbance\n    preset: step25\n"
                         "  recorder:\n    service: recorder\n";
  run_ok(yaml, fmu + "/run");
  expect_same_recording(native, fmu + "/run");
  expect_same_file(native + "/disturbance.torque.csv", fmu + "/run/disturbance.torque.csv");
}

TEST(FmuPlant, ValidateRefusesAMissingFmuNamingTheKey) {
  const auto r = run_cosim({"validate", scenario("cmg_fmu_plant"), "--set", "plant.fmu=nope.fmu"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'fmu' file nope.fmu does not exist"), std::string::npos) << r.output;
  EXPECT_EQ(lines_of(r.output).size(), 1u) << r.output;
}

TEST(FmuPlant, ValidateRefusesAVariableTheFmuDoesNotHave) {
  const auto r = run_cosim({"validate", scenario("cmg_fmu_plant"), "--set",
                            "plant.variables={state: {theta_x: theta_w}}"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("has no variable 'theta_w'"), std::string::npos) << r.output;
}

TEST(FmuPlant, ValidateAcceptsTheShippedScenario) {
  const auto r = run_cosim({"validate", scenario("cmg_fmu_plant")});
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
