// Scale of the scenario checks (issue 17, defect 9): the feedthrough order is iterative and
// linear (a 40,000-link chain used to overflow the stack), and a scenario is held to
// kMaxParticipants participants and kMaxLinks links with an error naming where it crosses.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "cosim/core/step_graph.hpp"

using cosim::feedthrough_order;
using cosim::parse_scenario;
using cosim::ScenarioError;
using cosim::StepGraph;

namespace {

using Edges = std::vector<std::pair<std::size_t, std::size_t>>;

std::string build_error(const cosim::Scenario& sc) {
  try {
    StepGraph::build(sc);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// plant -> sensor -> controller -> a0 -> a1 -> ... -> a{n-1} -> plant; the actuators pass their
// command on within the step (feedthrough), the plant breaks the loop. `loop` wires a0 to the last
// actuator instead of the controller, which closes an algebraic loop over every actuator.
std::string actuator_chain(std::size_t n, bool loop) {
  std::string text = "name: chain\nstep: 5ms\nduration: 1s\nparticipants:\n";
  text +=
      "  plant: {service: cmg_plant, inputs: {command: a" + std::to_string(n - 1) + ".command}}\n";
  text += "  sensor: {service: cmg_sensor, inputs: {state: plant.state}}\n";
  text += "  controller: {service: cmg_time_optimal, inputs: {measurement: sensor.measurement}}\n";
  for (std::size_t i = 0; i < n; ++i) {
    const std::string source =
        i == 0 ? (loop ? "a" + std::to_string(n - 1) : "controller") : "a" + std::to_string(i - 1);
    text += "  a" + std::to_string(i) + ": {service: cmg_actuator, inputs: {command: " + source +
            ".command}}\n";
  }
  return text;
}

}  // namespace

TEST(StepGraphScale, MillionNodeChainIsOrderedWithoutRecursion) {
  // Edges listed last to first, so the walk from node 0 goes the whole chain deep.
  const std::size_t n = 1'000'000;
  Edges edges;
  for (std::size_t i = n - 1; i > 0; --i) edges.emplace_back(i - 1, i);
  const auto found = feedthrough_order(n, edges);
  ASSERT_TRUE(found.cycle.empty());
  ASSERT_EQ(found.order.size(), n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(found.order[i], i);
}

TEST(StepGraphScale, CycleAtTheEndOfALongChainIsReturnedWhole) {
  // 0 -> 1 -> ... -> n-1 -> 100: the loop is 100 .. n-1, found only at the bottom of the walk.
  const std::size_t n = 300'000;
  Edges edges;
  for (std::size_t i = 0; i + 1 < n; ++i) edges.emplace_back(i, i + 1);
  edges.emplace_back(n - 1, 100);
  const auto found = feedthrough_order(n, edges);
  EXPECT_TRUE(found.order.empty());
  ASSERT_EQ(found.cycle.size(), n - 100 + 1);
  EXPECT_EQ(found.cycle.front(), 100u);
  EXPECT_EQ(found.cycle.back(), 100u);
  for (std::size_t k = 0; k + 2 < found.cycle.size(); ++k)
    ASSERT_EQ(found.cycle[k + 1], found.cycle[k] + 1);
}

TEST(StepGraphScale, OrderFollowsEveryEdgeOfADiamondLattice) {
  // Each node i feeds i+1 and i+2: many paths, each node still placed once, sources first.
  const std::size_t n = 200'000;
  Edges edges;
  for (std::size_t i = 0; i < n; ++i) {
    if (i + 2 < n) edges.emplace_back(i, i + 2);
    if (i + 1 < n) edges.emplace_back(i, i + 1);
  }
  const auto found = feedthrough_order(n, edges);
  ASSERT_EQ(found.order.size(), n);
  std::vector<std::size_t> position(n, n);
  for (std::size_t k = 0; k < n; ++k) position[found.order[k]] = k;
  for (const auto& [from, to] : edges) ASSERT_LT(position[from], position[to]);
}

TEST(StepGraphScale, ChainOfTheMostParticipantsIsOrderedAndItsLoopNamed) {
  const auto g = StepGraph::build(parse_scenario(actuator_chain(253, false), "c.yaml"));
  const auto& o = g.order();
  ASSERT_EQ(o.size(), 256u);
  const auto at = [&](const std::string& n) {
    return std::find(o.begin(), o.end(), n) - o.begin();
  };
  EXPECT_LT(at("controller"), at("a0"));
  EXPECT_LT(at("sensor"), at("controller"));
  for (int i = 1; i < 253; ++i)
    ASSERT_LT(at("a" + std::to_string(i - 1)), at("a" + std::to_string(i)));

  const std::string e = build_error(parse_scenario(actuator_chain(253, true), "c.yaml"));
  EXPECT_EQ(e.rfind("c.yaml:8:3: algebraic loop: a0 -> a1 -> a2 -> ", 0), 0u) << e;
  EXPECT_NE(e.find(" -> a251 -> a252 -> a0 (each passes"), std::string::npos) << e;
}

TEST(StepGraphScale, MoreParticipantsThanTheRosterHoldsAreRefusedInMemoryToo) {
  // parse_scenario refuses participant 257 of a file (scenario_input_test); a scenario built in
  // memory meets the same limit in StepGraph::build.
  auto sc = parse_scenario(actuator_chain(253, false), "c.yaml");
  ASSERT_EQ(sc.participants.size(), 256u);
  auto extra = sc.participants.back();
  extra.name = "a253";
  extra.where.line = 261;
  sc.participants.push_back(extra);
  EXPECT_EQ(build_error(sc),
            "c.yaml:261:3: participant 'a253' is number 257 of 257: a run has at most 256 "
            "participants (the roster's bound)");
}

TEST(StepGraphScale, LinksBeyondTheLimitAreRefusedAtTheParticipantThatCrossesIt) {
  // 200 disturbances and recorders that record every output: 200 links per recorder, so the
  // 21st recorder takes the scenario from 4,000 to 4,200 links (limit 4,096).
  const auto scenario_with = [](int recorders) {
    std::string text = "name: wide\nstep: 5ms\nduration: 1s\nparticipants:\n";
    for (int i = 0; i < 200; ++i)
      text += "  d" + std::to_string(i) + ": {service: cmg_disturbance, preset: step25}\n";
    for (int i = 0; i < recorders; ++i)
      text += "  rec" + std::to_string(i) + ": {service: recorder}\n";
    return parse_scenario(text, "w.yaml");
  };
  const auto g = StepGraph::build(scenario_with(20));
  EXPECT_EQ(g.edges().size(), 4000u);
  EXPECT_EQ(g.readers_of("d7.torque"), 20);
  EXPECT_EQ(build_error(scenario_with(25)),
            "w.yaml:225:3: participant 'rec20': its links take the scenario to 4200 links (wired "
            "inputs and recorded signals); a scenario has at most 4096");
}
