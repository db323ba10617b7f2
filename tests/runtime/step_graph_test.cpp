// Validation against the service catalog and the algebraic-loop check (cf. Drake's
// DiagramBuilder::ThrowIfAlgebraicLoopsExist).
#include "cosim/core/step_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using cosim::parse_scenario;
using cosim::ScenarioError;
using cosim::StepGraph;

namespace {

const char* kLoop = R"(name: loop
step: 5ms
duration: 1s
participants:
  act_a:
    service: cmg_actuator
    delay_steps: 1
    inputs: {command: act_b.command}
  act_b:
    service: cmg_actuator
    inputs: {command: act_a.command}
)";

const char* kDemo = R"(name: demo
step: 5ms
duration: 1s
participants:
  plant:
    service: cmg_plant
    inputs: {command: controller.command, disturbance: disturbance.torque}
  sensor:
    service: cmg_sensor
    inputs: {state: plant.state}
  controller:
    service: cmg_time_optimal
    inputs: {measurement: sensor.measurement}
  disturbance:
    service: cmg_disturbance
    preset: step25
  recorder:
    service: recorder
)";

std::string build_error(const std::string& text) {
  try {
    StepGraph::build(parse_scenario(text, "g.yaml"));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

}  // namespace

TEST(StepGraph, DemoOrdersFeedthroughChainAfterThePlant) {
  const auto g = StepGraph::build(parse_scenario(kDemo, "g.yaml"));
  const auto& o = g.order();
  auto pos = [&](const std::string& n) { return std::find(o.begin(), o.end(), n) - o.begin(); };
  EXPECT_LT(pos("sensor"), pos("controller"));
  // Recorder reads every output: 4 signals.
  EXPECT_EQ(g.readers_of("plant.state"), 2);  // sensor + recorder
  EXPECT_EQ(g.readers_of("controller.command"), 2);
}

TEST(StepGraph, AlgebraicLoopIsRefusedNamingTheCycle) {
  const std::string e = build_error(kLoop);
  EXPECT_NE(e.find("algebraic loop"), std::string::npos) << e;
  EXPECT_NE(e.find("act_a -> act_b -> act_a"), std::string::npos) << e;
  EXPECT_NE(e.find("g.yaml:"), std::string::npos) << e;
}

TEST(StepGraph, UnknownServiceNamesTheKnownOnes) {
  const std::string e = build_error(replaced(kDemo, "cmg_time_optimal", "cmg_time_optimus"));
  EXPECT_NE(e.find("g.yaml:12:14"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown service 'cmg_time_optimus'"), std::string::npos) << e;
  EXPECT_NE(e.find("cmg_time_optimal"), std::string::npos) << e;
}

TEST(StepGraph, MissingParticipantIsNamedWithTheWire) {
  const std::string e = build_error(replaced(kDemo, "controller.command", "ctrl.command"));
  EXPECT_NE(e.find("g.yaml:7"), std::string::npos) << e;
  EXPECT_NE(e.find("'ctrl', which is not a participant"), std::string::npos) << e;
}

TEST(StepGraph, TypeMismatchIsRefused) {
  const std::string e =
      build_error(replaced(kDemo, "{state: plant.state}", "{state: controller.command}"));
  EXPECT_NE(e.find("expects CmgState but controller.command is CmgCommand"), std::string::npos)
      << e;
}

TEST(StepGraph, UnknownSettingAndMissingRequiredInput) {
  EXPECT_NE(build_error(replaced(kDemo, "preset: step25", "presett: step25"))
                .find("'presett' is not a setting of service cmg_disturbance"),
            std::string::npos);
  EXPECT_NE(build_error(replaced(kDemo, "inputs: {measurement: sensor.measurement}", "alpha: 0.1"))
                .find("required input 'measurement'"),
            std::string::npos);
}

TEST(StepGraph, RecorderSignalsMustExist) {
  const std::string text =
      replaced(kDemo, "service: recorder", "service: recorder\n    record: [plant.stat]");
  EXPECT_NE(build_error(text).find("'plant.stat'"), std::string::npos);
}
