#pragma once
// The dependency graph of one step, built from declared ports and feedthrough (cf. Drake's
// DiagramBuilder::ThrowIfAlgebraicLoopsExist). An edge source -> consumer exists for every wired
// input; it is a *feedthrough* edge when the consumer needs that input before it can publish its
// own outputs of the same step. A cycle of feedthrough edges is an algebraic loop: no
// participant on it could ever start the step.
#include <string>
#include <vector>

#include "cosim/core/scenario.hpp"
#include "cosim/core/service_catalog.hpp"

namespace cosim {

struct StepEdge {
  std::string source;    // participant writing the signal
  std::string port;      // its output port
  std::string consumer;  // participant reading it
  std::string input;     // consumer's input name
  bool feedthrough = false;
};

// A validated scenario: every service known, every setting key known, every input wired to an
// existing output of the right type, the recorder's signals exist, no algebraic loop.
class StepGraph {
 public:
  // Throws ScenarioError naming the place and the problem.
  static StepGraph build(const Scenario& scenario);

  const std::vector<StepEdge>& edges() const { return edges_; }
  // Participants in an order where every feedthrough source precedes its consumers.
  const std::vector<std::string>& order() const { return order_; }
  // Number of readers expected on a signal "source.port" (consumers + recorders).
  int readers_of(const std::string& signal) const;

 private:
  std::vector<StepEdge> edges_;
  std::vector<std::string> order_;
};

// The signals a recorder participant records: its `record:` list, or every output of every
// participant when the list is absent. Throws ScenarioError for an unknown signal.
std::vector<std::string> recorded_signals(const Scenario& scenario,
                                          const ParticipantSpec& recorder);

// The output spec of "source.port", or nullptr.
const OutputSpec* find_output(const Scenario& scenario, const std::string& source,
                              const std::string& port);

}  // namespace cosim
