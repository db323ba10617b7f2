#include "cosim/core/run_config_scenario.hpp"

#include <sstream>

namespace cosim {

Scenario scenario_of(const RunConfig& config) {
  std::vector<Override> overrides;
  std::stringstream ss(config.overrides);
  std::string line;
  while (std::getline(ss, line))
    if (!line.empty()) overrides.push_back(parse_override(line));
  return parse_scenario(config.scenario_yaml,
                        config.scenario_origin.empty() ? "<run config>" : config.scenario_origin,
                        overrides);
}

}  // namespace cosim
