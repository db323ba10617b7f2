#pragma once
// Typed, located access to a participant's settings in a scenario. Every conversion error names
// the file, line and column, the participant, the key and what was expected.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cosim/core/scenario_error.hpp"
#include "cosim/sim_time.hpp"

namespace cosim {

class Settings {
 public:
  Settings() = default;
  Settings(YAML::Node node, std::string origin, std::string owner);

  // `key` may be dotted: "initial_state.theta_x".
  bool has(const std::string& key) const;
  double get_double(const std::string& key, double fallback) const;
  // `value` (this mapping's entry `key`, taken as is: an FMU variable's name may hold dots) as
  // a finite number, or fail naming key the way get_double does.
  double number(const std::string& key, const YAML::Node& value) const;
  std::int64_t get_int(const std::string& key, std::int64_t fallback) const;
  bool get_bool(const std::string& key, bool fallback) const;
  std::string get_string(const std::string& key, const std::string& fallback) const;
  std::vector<std::string> get_string_list(const std::string& key) const;  // empty if absent
  std::vector<double> get_double_list(const std::string& key) const;       // empty if absent
  SimTimeNs get_duration(const std::string& key, SimTimeNs fallback) const;
  Settings child(const std::string& key) const;  // empty Settings when absent
  // The mappings of a list (`schedule: [{at: 0s, ...}, ...]`), each owned as "KEY[i]" in
  // messages; empty when absent. Fails when it is not a list of mappings.
  std::vector<Settings> child_list(const std::string& key) const;
  std::vector<std::string> keys() const;  // keys of this mapping, in file order

  SourceLocation where(const std::string& key = "") const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  const std::string& owner() const { return owner_; }
  const YAML::Node& node() const { return node_; }

 private:
  std::optional<YAML::Node> find(const std::string& key) const;
  YAML::Node node_;
  std::string origin_;
  std::string owner_;  // e.g. "participant 'sensor'"
};

SourceLocation location_of(const YAML::Node& node, const std::string& origin);
// Marks a node (and its children) as coming from the command line: location_of reports `where`.
void register_override_node(const YAML::Node& node, const std::string& where);

}  // namespace cosim
