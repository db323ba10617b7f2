// Scenario parsing: structure, overrides, and errors that name the place.
#include "cosim/core/scenario.hpp"

#include <gtest/gtest.h>

using cosim::parse_scenario;
using cosim::ScenarioError;

namespace {

const char* kMinimal = R"(name: t
step: 5ms
duration: 1s
seed: 7
participants:
  plant:
    service: cmg_plant
    initial_state: {theta_x: 1.0e-4}
    inputs: {command: controller.command}
  controller:
    service: cmg_time_optimal
    inputs: {measurement: sensor.measurement}
  sensor:
    service: cmg_sensor
    delay_steps: 2
    inputs: {state: plant.state}
)";

std::string error_of(const std::string& text, std::vector<cosim::Override> ov = {}) {
  try {
    parse_scenario(text, "s.yaml", ov);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Scenario, ParsesClockSeedParticipantsAndWiring) {
  const auto sc = parse_scenario(kMinimal, "s.yaml");
  EXPECT_EQ(sc.name, "t");
  EXPECT_EQ(sc.step_ns, 5'000'000);
  EXPECT_EQ(sc.steps, 200);
  EXPECT_EQ(sc.seed, 7u);
  ASSERT_EQ(sc.participants.size(), 3u);
  EXPECT_EQ(sc.participants[0].name, "plant");  // file order is kept
  const auto* w = sc.find("plant")->find_input("command");
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->source, "controller");
  EXPECT_EQ(w->port, "command");
  EXPECT_EQ(w->where.line, 9);
  EXPECT_DOUBLE_EQ(sc.find("plant")->settings.get_double("initial_state.theta_x", 0), 1e-4);
}

TEST(Scenario, OverridesApplyToClockAndParticipantSettings) {
  const auto sc = parse_scenario(kMinimal, "s.yaml",
                                 {{"step", "1ms"},
                                  {"duration", "2s"},
                                  {"seed", "9"},
                                  {"sensor.delay_steps", "4"},
                                  {"plant.initial_state.theta_y", "5e-4"}});
  EXPECT_EQ(sc.steps, 2000);
  EXPECT_EQ(sc.seed, 9u);
  EXPECT_EQ(sc.find("sensor")->settings.get_int("delay_steps", 0), 4);
  EXPECT_DOUBLE_EQ(sc.find("plant")->settings.get_double("initial_state.theta_y", 0), 5e-4);
  EXPECT_DOUBLE_EQ(sc.find("plant")->settings.get_double("initial_state.theta_x", 0), 1e-4);
  // The resolved text re-parses to the same scenario (what participants receive).
  const auto again = parse_scenario(sc.to_yaml(), "<resolved>");
  EXPECT_EQ(again.steps, 2000);
  EXPECT_EQ(again.find("sensor")->settings.get_int("delay_steps", 0), 4);
}

TEST(Scenario, SyntaxErrorNamesFileLineAndColumn) {
  const std::string e = error_of("name: t\nstep: [5ms\nduration: 1s\n");
  EXPECT_NE(e.find("s.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(Scenario, NegativeStepIsRefusedWithItsLine) {
  std::string text = kMinimal;
  text.replace(text.find("step: 5ms"), 9, "step: -5ms");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("s.yaml:2:7: step"), std::string::npos) << e;
  EXPECT_NE(e.find("negative"), std::string::npos) << e;
}

TEST(Scenario, OverrideOfUnknownParticipantIsRefused) {
  const std::string e = error_of(kMinimal, {{"sensr.delay_steps", "4"}});
  EXPECT_NE(e.find("--set sensr.delay_steps"), std::string::npos) << e;
  EXPECT_NE(e.find("sensor"), std::string::npos) << e;  // lists the participants
}

TEST(Scenario, DurationMustBeWholeSteps) {
  const std::string e = error_of(kMinimal, {{"step", "3ms"}});
  EXPECT_NE(e.find("whole number of steps"), std::string::npos) << e;
}

TEST(Scenario, MalformedWireIsRefused) {
  std::string text = kMinimal;
  text.replace(text.find("controller.command"), 18, "controller");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("s.yaml:9"), std::string::npos) << e;
  EXPECT_NE(e.find("PARTICIPANT.PORT"), std::string::npos) << e;
}

TEST(Scenario, ParseOverrideNeedsKeyEqualsValue) {
  EXPECT_THROW(cosim::parse_override("sensor.delay_steps"), ScenarioError);
  const auto ov = cosim::parse_override("swaps=[]");
  EXPECT_EQ(ov.key, "swaps");
  EXPECT_EQ(ov.value, "[]");
}
