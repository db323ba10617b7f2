#pragma once
// A scenario file: the run's clock, seed and participants (service, role, settings, wiring).
// Parsing checks only the structure; StepGraph::build (step_graph.hpp) checks services,
// ports, types and algebraic loops against the service catalog.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cosim/core/scenario_error.hpp"
#include "cosim/core/settings.hpp"
#include "cosim/sim_time.hpp"

namespace cosim {

// What a run can carry (idl/cosim_protocol.idl): names and roles travel in string<64> fields,
// the roster is a sequence<RosterEntry, 256>. parse_scenario refuses anything beyond these, so
// that `cosim validate` refuses whatever `cosim run` would.
inline constexpr std::size_t kMaxParticipants = 256;
inline constexpr std::size_t kMaxNameLength = 63;  // participant names and roles
// A generated run id is NAME_PID_RANDOM (orchestrator/src/run_session.cpp): '_', a pid of at
// most 7 digits (Linux caps pid_max at 2^22), '_', 8 hex digits. It travels in string<64>.
inline constexpr std::size_t kRunIdBound = 64;
inline constexpr std::size_t kRunIdSuffixMax = 17;
inline constexpr std::size_t kMaxScenarioNameLength = kRunIdBound - kRunIdSuffixMax;  // 47

// `inputs: {command: controller.command}` -> {input "command", source "controller", port "command"}
struct InputWire {
  std::string input;
  std::string source;
  std::string port;
  SourceLocation where;
  std::string signal() const { return source + "." + port; }
};

// Where participants can run besides the orchestrator's host (issue 13):
// `hosts: {ctl: {address: 10.77.0.2, launch: "ip netns exec cosimtb-h2"}}`. `address` is the
// host's IPv4 address on the network the run uses (DDS discovers by unicast between the hosts'
// addresses, dds_host_config.hpp); `launch` is the command prefix `cosim run` starts a process
// there with (`ssh user@host`, `ip netns exec NS`); without it the host's participants are
// started by hand (`cosim orchestrate` + the service's own command).
struct HostSpec {
  std::string name;
  std::string address;
  std::string launch;
  SourceLocation where;
};

struct ParticipantSpec {
  std::string name;
  std::string role;  // defaults to the name
  // A role may have one active instance and any number of standbys (`standby: true`). A standby
  // gets the same inputs; with `shadow: true` (the default) it publishes its outputs marked as
  // shadow: recorded, never consumed. `after_swap: exit` makes an outgoing instance exit
  // instead of staying as a standby.
  bool standby = false;
  bool shadow = true;
  bool exit_after_swap = false;
  std::string service;
  std::string dds;   // optional per-participant vendor override ("fast" | "cyclone")
  std::string host;  // a name in Scenario::hosts; "" = the orchestrator's host
  std::vector<InputWire> inputs;
  Settings settings;  // the participant's whole mapping
  SourceLocation where;
  const InputWire* find_input(const std::string& input) const;
};

// `swaps: [{at: 1s, role: controller, to: controller_b}]` (or `at_step: 200`; `strict: true`).
struct ScheduledSwap {
  StepIndex at_step = 0;  // resolved from `at` (the first step starting at or after it)
  std::string role;
  std::string to;
  bool strict = false;
  SourceLocation where;
};

// What to do when a participant is lost: `failover` to a standby of its role (the default when
// it has one), `abort` the run (the default otherwise), or `pause` until a replacement joins
// under the same name. `faults: {lease: 1s, step_deadline: 10s, policy: failover}`; a
// participant's own `on_fault:` overrides the policy for it.
struct FaultSettings {
  SimTimeNs lease_ns = 1'000'000'000;           // DDS liveliness lease of every participant
  SimTimeNs step_deadline_ns = 10'000'000'000;  // a step not done by then is a fault
  SimTimeNs pause_timeout_ns = 60'000'000'000;  // `pause`: how long to wait for a replacement
  std::string policy;                           // "" = by role (see above)
};

struct Scenario {
  std::string name;
  std::string description;
  std::string origin;  // file path, or "<run config>"
  SimTimeNs step_ns = 0;
  SimTimeNs duration_ns = 0;
  StepIndex steps = 0;
  std::uint64_t seed = 0;
  std::vector<ParticipantSpec> participants;
  Settings metrics;  // the optional `metrics:` mapping
  std::vector<ScheduledSwap> swaps;
  FaultSettings faults;
  std::vector<HostSpec> hosts;
  // `security: {dir: PATH}` (issue 14): DDS-Security with the identities `cosim pki init PATH`
  // made; "" = off. A relative PATH is relative to the directory `cosim run` runs in.
  std::string security_dir;
  YAML::Node root;  // the resolved document (overrides applied)

  const ParticipantSpec* find(const std::string& name) const;
  const HostSpec* find_host(const std::string& name) const;
  // The instances of a role, in scenario order (the active one and its standbys).
  std::vector<const ParticipantSpec*> members_of(const std::string& role) const;
  bool has_standbys() const;  // some role has more than one instance
  // Whose name a participant's output topics carry: its role when the role has several
  // instances (they share the topics and are told apart by the sample header), else its name.
  std::string topic_owner(const std::string& participant) const;
  // The fault policy for a participant: its `on_fault`, the scenario's, or by role.
  std::string fault_policy(const std::string& participant) const;
  std::string to_yaml() const;  // the resolved scenario, re-parseable
};

// Throws ScenarioError at the first participant beyond kMaxParticipants.
void check_participant_count(const Scenario& scenario);

// A `--set KEY=VALUE` override. VALUE is read as YAML (so `[]`, `4`, `5ms`, `[0, 4, 0, 4]`).
struct Override {
  std::string key;
  std::string value;
};
Override parse_override(const std::string& key_equals_value);  // throws ScenarioError

// Refuses (ScenarioError, one line naming file:line:col) text that is not UTF-8, YAML syntax
// errors, a second document, duplicate or non-scalar mapping keys, and every structural problem.
Scenario parse_scenario(const std::string& text, const std::string& origin,
                        const std::vector<Override>& overrides = {});
Scenario load_scenario_file(const std::string& path, const std::vector<Override>& overrides = {});
// The file's text; throws ScenarioError naming the file when it cannot be read.
std::string read_scenario_file(const std::string& path);

}  // namespace cosim
