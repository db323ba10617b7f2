#pragma once
// A scenario file: the run's clock, seed and participants (service, role, settings, wiring).
// Parsing checks only the structure; validate_scenario (scenario_validation.hpp) checks services,
// ports, types and algebraic loops against the service catalog.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "cosim/core/scenario_error.hpp"
#include "cosim/core/settings.hpp"
#include "cosim/sim_time.hpp"

namespace cosim {

// `inputs: {command: controller.command}` -> {input "command", source "controller", port "command"}
struct InputWire {
  std::string input;
  std::string source;
  std::string port;
  SourceLocation where;
  std::string signal() const { return source + "." + port; }
};

struct ParticipantSpec {
  std::string name;
  std::string role;  // defaults to the name
  std::string service;
  std::string dds;  // optional per-participant vendor override ("fast" | "cyclone")
  std::vector<InputWire> inputs;
  Settings settings;  // the participant's whole mapping
  SourceLocation where;
  const InputWire* find_input(const std::string& input) const;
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
  YAML::Node root;   // the resolved document (overrides applied)

  const ParticipantSpec* find(const std::string& name) const;
  std::string to_yaml() const;  // the resolved scenario, re-parseable
};

// A `--set KEY=VALUE` override. VALUE is read as YAML (so `[]`, `4`, `5ms`, `[0, 4, 0, 4]`).
struct Override {
  std::string key;
  std::string value;
};
Override parse_override(const std::string& key_equals_value);  // throws ScenarioError

Scenario parse_scenario(const std::string& text, const std::string& origin,
                        const std::vector<Override>& overrides = {});
Scenario load_scenario_file(const std::string& path, const std::vector<Override>& overrides = {});
// The file's text; throws ScenarioError naming the file when it cannot be read.
std::string read_scenario_file(const std::string& path);

}  // namespace cosim
