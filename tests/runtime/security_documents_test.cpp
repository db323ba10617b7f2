// The DDS-Security documents of a secured run (issue 14), derived from the scenario's wiring
// (orchestrator/src/security_documents.cpp): each participant may publish only its own outputs
// and the protocol topics a participant writes, subscribe only to what it reads; only the
// orchestrator writes grants, roster and run config; cosim swap only asks for swaps.
#include "cosim/orchestrator/security_documents.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "cosim/core/security_dir.hpp"

namespace {

const char* const kScenario = R"(name: secured
step: 5ms
duration: 1s
participants:
  plant: {service: cmg_plant, inputs: {command: controller.command}}
  sensor: {service: cmg_sensor, inputs: {state: plant.state}}
  controller: {service: cmg_time_optimal, inputs: {measurement: sensor.measurement}}
  controller_b: {service: cmg_time_energy, role: controller, standby: true,
                 inputs: {measurement: sensor.measurement}}
  recorder: {service: recorder}
)";

const cosim::IdentityGrants& of(const std::vector<cosim::IdentityGrants>& all,
                                const std::string& identity) {
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const auto& g) { return g.identity == identity; });
  if (it == all.end()) throw std::runtime_error("no identity " + identity);
  return *it;
}

bool has(const std::vector<std::string>& topics, const std::string& t) {
  return std::find(topics.begin(), topics.end(), t) != topics.end();
}

}  // namespace

TEST(SecurityDocuments, EachParticipantPublishesOnlyItsOwnOutputsAndReadsOnlyItsInputs) {
  const auto all = cosim::grants_of(cosim::parse_scenario(kScenario, "secured.yaml"));
  ASSERT_EQ(all.size(), 7u);  // orchestrator, swap, five participants
  const auto& sensor = of(all, "sensor");
  EXPECT_TRUE(has(sensor.publish, "cosim/d/sensor/measurement"));
  EXPECT_FALSE(has(sensor.publish, "cosim/d/controller/command"));  // the issue's own example
  EXPECT_TRUE(has(sensor.publish, "cosim/done"));
  EXPECT_TRUE(has(sensor.publish, "cosim/alive/sensor"));
  EXPECT_FALSE(has(sensor.publish, "cosim/grant/*"));
  EXPECT_FALSE(has(sensor.publish, "cosim/roster"));
  EXPECT_TRUE(has(sensor.subscribe, "cosim/d/plant/state"));
  EXPECT_TRUE(has(sensor.subscribe, "cosim/grant/sensor"));
  EXPECT_FALSE(has(sensor.subscribe, "cosim/d/controller/command"));
  // The standby of the role gets the role's output topic (its topic owner is the role).
  EXPECT_TRUE(has(of(all, "controller_b").publish, "cosim/d/controller/command"));
  EXPECT_TRUE(has(of(all, "controller").publish, "cosim/d/controller/command"));
  // Recorded samples travel in record batches: each participant writes its own, the recorder
  // reads them all and no data topic.
  EXPECT_TRUE(has(sensor.publish, "cosim/r/sensor"));
  EXPECT_FALSE(has(sensor.publish, "cosim/r/plant"));
  EXPECT_TRUE(has(of(all, "recorder").subscribe, "cosim/r/*"));
  EXPECT_FALSE(has(of(all, "recorder").subscribe, "cosim/d/*/*"));
  EXPECT_TRUE(of(all, "recorder").publish.size() == 5u);  // protocol topics only
}

TEST(SecurityDocuments, OnlyTheOrchestratorGrantsAndOnlyTheSwapToolAsksForSwaps) {
  const auto all = cosim::grants_of(cosim::parse_scenario(kScenario, "secured.yaml"));
  const auto& orch = of(all, cosim::kOrchestratorIdentity);
  for (const char* t : {"cosim/grant/*", "cosim/roster", "cosim/run_config", "cosim/shutdown"})
    EXPECT_TRUE(has(orch.publish, t)) << t;
  for (const auto& g : all) {
    if (g.identity == cosim::kOrchestratorIdentity) continue;
    for (const char* t : {"cosim/grant/*", "cosim/roster", "cosim/run_config"}) {
      EXPECT_FALSE(has(g.publish, t)) << g.identity << " " << t;
    }
  }
  const auto& swap = of(all, cosim::kSwapIdentity);
  EXPECT_EQ(swap.publish, std::vector<std::string>{"cosim/swap_request"});
  EXPECT_EQ(swap.subscribe, (std::vector<std::string>{"cosim/swap_reply", "cosim/run_config"}));
  for (const auto& g : all) {
    if (g.identity != cosim::kSwapIdentity) {
      EXPECT_FALSE(has(g.publish, "cosim/swap_request")) << g.identity;
    }
  }
}

TEST(SecurityDocuments, ThePermissionsNameTheSubjectThePartitionsAndDenyTheRest) {
  const auto all = cosim::grants_of(cosim::parse_scenario(kScenario, "secured.yaml"));
  const std::string x =
      cosim::permissions_xml(of(all, "sensor"), "2026-12-20T00:00:00", "2036-12-21T00:00:00");
  EXPECT_NE(x.find("<subject_name>CN=sensor,O=cosim</subject_name>"), std::string::npos);
  EXPECT_NE(x.find("<partition>cosim_*</partition>"), std::string::npos);
  EXPECT_NE(x.find("<topic>cosim/d/sensor/measurement</topic>"), std::string::npos);
  EXPECT_EQ(x.find("cosim/d/controller/command"), std::string::npos);
  EXPECT_NE(x.find("<default>DENY</default>"), std::string::npos);
  EXPECT_EQ(cosim::certificate_subject("sensor"), "/O=cosim/CN=sensor");
  const std::string g = cosim::governance_xml();
  EXPECT_NE(g.find("<allow_unauthenticated_participants>false"), std::string::npos);
  EXPECT_NE(g.find("<enable_join_access_control>true"), std::string::npos);
  EXPECT_NE(g.find("<data_protection_kind>ENCRYPT"), std::string::npos);
  EXPECT_NE(g.find("<discovery_protection_kind>ENCRYPT"), std::string::npos);
}

TEST(SecurityDocuments, AParticipantNamedAsAToolsIdentityIsRefused) {
  const auto sc = cosim::parse_scenario(
      "name: x\nstep: 5ms\nduration: 1s\nparticipants:\n  cosim_swap: {service: cmg_plant}\n",
      "x.yaml");
  EXPECT_THROW((void)cosim::grants_of(sc), std::invalid_argument);
}
