#pragma once
// The dependency graph of one step, built from declared ports and feedthrough (cf. Drake's
// DiagramBuilder::ThrowIfAlgebraicLoopsExist). An edge source -> consumer exists for every wired
// input; it is a *feedthrough* edge when the consumer needs that input before it can publish its
// own outputs of the same step. A cycle of feedthrough edges is an algebraic loop: no
// participant on it could ever start the step.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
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
  bool event = false;  // the signal is of an event type (is_event_type): sent only on change
};

// The most links (wired inputs plus recorded signals) a scenario may have: every link is a DDS
// reader and a sample per step, 16 per participant at kMaxParticipants. Beyond it StepGraph::build
// refuses the scenario at the participant whose link crosses the limit.
inline constexpr std::size_t kMaxLinks = 4096;

// An order of nodes 0..n-1 in which the source of every edge (from, to) comes before its
// consumer: depth first from each node in turn, iterative and O(n + edges). On a cycle, `order`
// is empty and `cycle` holds one, its first node repeated at the end.
struct FeedthroughOrder {
  std::vector<std::size_t> order;
  std::vector<std::size_t> cycle;
};
FeedthroughOrder feedthrough_order(std::size_t nodes,
                                   const std::vector<std::pair<std::size_t, std::size_t>>& edges);

// A validated scenario: every service known, every setting key known, every input wired to an
// existing output of the right type, the recorder's signals exist, no algebraic loop, at most
// kMaxParticipants participants and kMaxLinks links.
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

// Who needs which protocol messages, derived once from the graph (orchestrator and participants
// compute the same thing from the same scenario). Fewer messages per step is most of the step
// rate on a 2-core host, where the loop is bound by socket system calls.
//
// Implied grant: a sample of step k from a producer that has a feedthrough input was written in
// its outputs(k), which ran only after that producer had grant k. A participant with such an
// input (feedthrough for it, or any input if it has no feedthrough input at all, so that it never
// waits on it before the grant) learns "grant k" from the sample and is not sent grants after
// step 0. Producers without feedthrough publish step k early (after update(k-1)), so their
// samples imply nothing.
//
// Implied done: a participant without update work (has_update false) has finished step k once
// its outputs of step k exist; if some consumer of its outputs reports done (or has its done
// implied in turn), that consumer's done(k) proves it. Such a participant sends a done only to
// report a failure. Plants and the recorder always report done.
struct StepRole {
  bool needs_grant = true;   // sent grants for every step (all get step 0 and re-sends)
  bool reports_done = true;  // sends StepDone on success
  std::vector<std::string> grant_implying_inputs;  // its input names (recorder: signal names)
};
std::map<std::string, StepRole> step_roles(const Scenario& scenario, const StepGraph& graph);

// The signals a recorder participant records: its `record:` list, or every output of every
// participant when the list is absent. Throws ScenarioError for an unknown signal.
std::vector<std::string> recorded_signals(const Scenario& scenario,
                                          const ParticipantSpec& recorder);

// The output spec of "source.port", or nothing.
std::optional<OutputSpec> find_output(const Scenario& scenario, const std::string& source,
                                      const std::string& port);

}  // namespace cosim
