// Standbys, scheduled swaps and fault policies in a scenario (issue 6), the step roles they
// imply, and the state-handover envelope.
#include <gtest/gtest.h>

#include "cosim/core/scenario.hpp"
#include "cosim/core/state_blob.hpp"
#include "cosim/core/step_graph.hpp"

namespace {

const char* kSwap = R"(name: t
step: 5ms
duration: 3s
participants:
  plant:
    service: cmg_plant
    inputs: {command: controller.command}
  sensor:
    service: cmg_sensor
    inputs: {state: plant.state}
  controller:
    service: cmg_time_optimal
    role: controller
    inputs: {measurement: sensor.measurement}
  controller_b:
    service: cmg_time_energy
    role: controller
    standby: true
    shadow: false
    inputs: {measurement: sensor.measurement}
swaps:
  - {at: 1s, role: controller, to: controller_b}
  - {at_step: 450, role: controller, to: controller, strict: true}
faults: {lease: 500ms, step_deadline: 2s, policy: pause, pause_timeout: 30s}
)";

std::string error_of(const std::string& text, std::vector<cosim::Override> ov = {}) {
  try {
    cosim::StepGraph::build(cosim::parse_scenario(text, "s.yaml", ov));
  } catch (const cosim::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RosterScenario, ParsesStandbysSwapsAndFaults) {
  const auto sc = cosim::parse_scenario(kSwap, "s.yaml");
  const auto members = sc.members_of("controller");
  ASSERT_EQ(members.size(), 2u);
  EXPECT_FALSE(members[0]->standby);
  EXPECT_TRUE(members[1]->standby);
  EXPECT_FALSE(members[1]->shadow);
  EXPECT_TRUE(sc.has_standbys());
  EXPECT_EQ(sc.topic_owner("controller_b"), "controller");
  EXPECT_EQ(sc.topic_owner("plant"), "plant");
  ASSERT_EQ(sc.swaps.size(), 2u);
  EXPECT_EQ(sc.swaps[0].at_step, 200);  // 1 s / 5 ms
  EXPECT_EQ(sc.swaps[0].to, "controller_b");
  EXPECT_EQ(sc.swaps[1].at_step, 450);
  EXPECT_TRUE(sc.swaps[1].strict);
  EXPECT_EQ(sc.faults.lease_ns, 500'000'000);
  EXPECT_EQ(sc.faults.step_deadline_ns, 2'000'000'000);
  EXPECT_EQ(sc.faults.pause_timeout_ns, 30'000'000'000);
  EXPECT_EQ(sc.fault_policy("plant"), "pause");
}

TEST(RosterScenario, PolicyDefaultsToFailoverWithAStandbyAndAbortWithout) {
  const auto sc = cosim::parse_scenario(kSwap, "s.yaml", {cosim::parse_override("faults={}")});
  EXPECT_EQ(sc.fault_policy("controller"), "failover");
  EXPECT_EQ(sc.fault_policy("plant"), "abort");
  const auto own = cosim::parse_scenario(
      kSwap, "s.yaml",
      {cosim::parse_override("faults={}"), cosim::parse_override("plant.on_fault=pause")});
  EXPECT_EQ(own.fault_policy("plant"), "pause");
}

TEST(RosterScenario, SwapsOffWithAnEmptyList) {
  const auto sc = cosim::parse_scenario(kSwap, "s.yaml", {cosim::parse_override("swaps=[]")});
  EXPECT_TRUE(sc.swaps.empty());
}

TEST(RosterScenario, BadRolesSwapsAndFaultsNameThePlace) {
  using cosim::parse_override;
  EXPECT_NE(error_of(kSwap, {parse_override("controller_b.standby=false")})
                .find("role 'controller' has two active instances"),
            std::string::npos);
  EXPECT_NE(error_of(kSwap, {parse_override("controller.standby=true")})
                .find("has only standby instances"),
            std::string::npos);
  EXPECT_NE(error_of(kSwap, {parse_override("swaps=[{at: 1s, role: controller, to: plant}]")})
                .find("'plant' is not an instance of role 'controller'"),
            std::string::npos);
  EXPECT_NE(
      error_of(kSwap, {parse_override("swaps=[{at: 9s, role: controller, to: controller_b}]")})
          .find("must fall inside the run"),
      std::string::npos);
  EXPECT_NE(error_of(kSwap, {parse_override("swaps=[{at: 1s, role: plant, to: plant}]")})
                .find("has no standby instance"),
            std::string::npos);
  EXPECT_NE(error_of(kSwap, {parse_override("swaps=[{role: controller, to: controller_b}]")})
                .find("exactly one of `at`"),
            std::string::npos);
  EXPECT_NE(error_of(kSwap, {parse_override("faults.policy=retry")})
                .find("must be failover, abort or pause"),
            std::string::npos);
  EXPECT_NE(error_of(kSwap, {parse_override("faults.lease=-1s")}), "");
  EXPECT_NE(error_of(kSwap, {parse_override("faults.when=now")}).find("is not a faults setting"),
            std::string::npos);
  EXPECT_NE(error_of(kSwap, {parse_override("controller.after_swap=vanish")})
                .find("must be 'standby' or 'exit'"),
            std::string::npos);
}

TEST(RosterStepRoles, WithStandbysEveryoneIsGrantedAndRoleInstancesReportDone) {
  const auto sc = cosim::parse_scenario(kSwap, "s.yaml");
  const auto roles = cosim::step_roles(sc, cosim::StepGraph::build(sc));
  for (const auto& [name, r] : roles) {
    EXPECT_TRUE(r.needs_grant) << name;
    EXPECT_TRUE(r.grant_implying_inputs.empty()) << name;
  }
  EXPECT_TRUE(roles.at("controller").reports_done);
  EXPECT_TRUE(roles.at("controller_b").reports_done);
}

TEST(StateBlob, RoundTripsAndRejectsWhatIsNotABlob) {
  cosim::StateBlob b{"tendon_two_phase", 3, {0, 1, 2, 250, 255}};
  const std::string hex = cosim::encode_state_blob(b);
  EXPECT_EQ(cosim::state_blob_bytes(hex), 4u + 1u + b.service.size() + 4u + 4u + 5u);
  EXPECT_EQ(cosim::decode_state_blob(hex), b);
  EXPECT_EQ(cosim::decode_state_blob(cosim::encode_state_blob({"cmg_time_optimal", 0, {}})).payload,
            std::vector<std::uint8_t>{});
  EXPECT_THROW(cosim::decode_state_blob("abc"), std::invalid_argument);             // odd
  EXPECT_THROW(cosim::decode_state_blob("zz"), std::invalid_argument);              // not hex
  EXPECT_THROW(cosim::decode_state_blob("00000000000000"), std::invalid_argument);  // magic
  EXPECT_THROW(cosim::decode_state_blob(hex.substr(0, hex.size() - 2)), std::invalid_argument);
}
