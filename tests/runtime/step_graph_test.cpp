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
  // Twice the same signal would be two writers of one CSV (the run then stalled 10 s at step 0).
  const std::string twice = replaced(kDemo, "service: recorder",
                                     "service: recorder\n    record: [plant.state, plant.state]");
  EXPECT_NE(build_error(twice).find("names 'plant.state' twice"), std::string::npos)
      << build_error(twice);
  // The recorder's set-up is not run by validate (it makes the files): its catalog entry
  // refuses what the set-up would (the run otherwise started and died at exit 3).
  const std::string never =
      replaced(kDemo, "service: recorder", "service: recorder\n    flush_every: 0");
  EXPECT_NE(build_error(never).find("'flush_every' must be >= 1, got 0"), std::string::npos)
      << build_error(never);
}

TEST(StepRoles, DemoSendsGrantsOnlyWhereNoInputImpliesThem) {
  const auto sc = parse_scenario(kDemo, "g.yaml");
  const auto roles = cosim::step_roles(sc, StepGraph::build(sc));
  // The sensor reads the plant's early-published state: it needs grants. So does the
  // disturbance (no inputs). The controller learns grant k from measurement k, the plant from
  // command k, the recorder from the measurement and command it records.
  EXPECT_TRUE(roles.at("sensor").needs_grant);
  EXPECT_TRUE(roles.at("disturbance").needs_grant);
  EXPECT_FALSE(roles.at("controller").needs_grant);
  EXPECT_FALSE(roles.at("plant").needs_grant);
  EXPECT_FALSE(roles.at("recorder").needs_grant);
  EXPECT_EQ(roles.at("plant").grant_implying_inputs, std::vector<std::string>{"command"});
  // Plants and the recorder report done; the others' dones are implied by their consumers'.
  EXPECT_TRUE(roles.at("plant").reports_done);
  EXPECT_TRUE(roles.at("recorder").reports_done);
  EXPECT_FALSE(roles.at("sensor").reports_done);
  EXPECT_FALSE(roles.at("controller").reports_done);
  EXPECT_FALSE(roles.at("disturbance").reports_done);
}

TEST(StepRoles, AnOutputNobodyReadsStillReportsDone) {
  const std::string text = R"(name: lone
step: 5ms
duration: 1s
participants:
  disturbance:
    service: cmg_disturbance
)";
  const auto sc = parse_scenario(text, "g.yaml");
  const auto roles = cosim::step_roles(sc, StepGraph::build(sc));
  EXPECT_TRUE(roles.at("disturbance").reports_done);
  EXPECT_TRUE(roles.at("disturbance").needs_grant);
}

// replay_source (cosim replay): its outputs come from its `outputs:` setting, typed by name,
// each with a recorded file; consumers are checked against those types like any output.
TEST(StepGraph, ReplaySourceOutputsAreTheTypesItsSettingsName) {
  const std::string src = replaced(kDemo, R"(  plant:
    service: cmg_plant
    inputs: {command: controller.command, disturbance: disturbance.torque})",
                                   R"(  plant:
    service: replay_source
    outputs: {state: CmgState}
    files: {state: plant.state.csv})");
  const auto g = StepGraph::build(parse_scenario(src, "g.yaml"));
  EXPECT_EQ(g.readers_of("plant.state"), 2);  // sensor + recorder
  const auto out = cosim::find_output(parse_scenario(src, "g.yaml"), "plant", "state");
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->type, cosim::TypeId::cmg_state);
  EXPECT_FALSE(cosim::find_output(parse_scenario(src, "g.yaml"), "plant", "saturation"));
  // A wrong type is refused where the consumer reads it, an unknown one where it is named.
  std::string e = build_error(replaced(src, "{state: CmgState}", "{state: CmgCommand}"));
  EXPECT_NE(e.find("expects CmgState but plant.state is CmgCommand"), std::string::npos) << e;
  e = build_error(replaced(src, "{state: CmgState}", "{state: CmgStat}"));
  EXPECT_NE(e.find("unknown data type 'CmgStat' (known: CmgState, CmgMeasurement"),
            std::string::npos)
      << e;
  e = build_error(replaced(src, "files: {state: plant.state.csv}", "files: {}"));
  EXPECT_NE(e.find("has no recorded CSV for output 'state'"), std::string::npos) << e;
}

// Issue 18: an event port (a plan, a target) sends nothing at most steps, so its samples never
// stand for grants and a consumer's done never stands for its writer's: the planner and the
// target schedule are granted and report their own dones.
TEST(StepRoles, EventPortsImplyNeitherGrantsNorDones) {
  const char* text = R"(name: split
step: 5ms
duration: 1s
participants:
  plant:
    service: tendon_plant
    inputs: {command: controller.command}
  targets:
    service: tendon_target_schedule
    schedule: [{at: 0s, alpha: 30, beta: 45, psi: 0}]
  planner:
    service: tendon_planner
    inputs: {state: plant.state, target: targets.target}
  controller:
    service: tendon_plan_executor
    inputs: {state: plant.state, plan: planner.plan}
  recorder:
    service: recorder
)";
  const auto sc = parse_scenario(text, "g.yaml");
  const auto g = StepGraph::build(sc);
  int event_edges = 0;
  for (const auto& e : g.edges()) event_edges += e.event ? 1 : 0;
  EXPECT_EQ(event_edges, 4);  // planner <- targets, controller <- planner, and their recordings
  const auto roles = cosim::step_roles(sc, g);
  EXPECT_TRUE(roles.at("controller").needs_grant);  // its plan input implies nothing
  EXPECT_TRUE(roles.at("planner").reports_done);    // nobody's done implies its own
  EXPECT_TRUE(roles.at("targets").reports_done);
  const auto& implying = roles.at("recorder").grant_implying_inputs;
  EXPECT_EQ(std::count(implying.begin(), implying.end(), "planner.plan"), 0);
  EXPECT_EQ(std::count(implying.begin(), implying.end(), "targets.target"), 0);
}

TEST(StepGraph, AnEventPortOfARoleWithStandbysIsAccepted) {
  const char* text = R"(name: split
step: 5ms
duration: 1s
participants:
  plant:
    service: tendon_plant
    inputs: {command: controller.command}
  planner:
    service: tendon_planner
    role: planner
    target: {alpha: 30, beta: 45, psi: 0}
    inputs: {state: plant.state}
  planner_b:
    service: tendon_planner
    role: planner
    standby: true
    target: {alpha: 30, beta: 45, psi: 0}
    inputs: {state: plant.state}
  controller:
    service: tendon_plan_executor
    inputs: {state: plant.state, plan: planner.plan}
)";
  // Both instances see the same targets and states and make the same promises; the consumer
  // keeps each instance's stream and reads the active one's (EventInput).
  const auto sc = parse_scenario(text, "g.yaml");
  const auto g = StepGraph::build(sc);
  const auto roles = cosim::step_roles(sc, g);
  EXPECT_TRUE(roles.at("planner").reports_done);
  EXPECT_TRUE(roles.at("planner_b").reports_done);
  EXPECT_TRUE(roles.at("controller").needs_grant);
}
