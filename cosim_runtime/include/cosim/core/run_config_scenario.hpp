#pragma once
// The scenario a RunConfig carries, parsed as the orchestrator parsed it: the file's own text,
// its origin and the --set overrides (one KEY=VALUE per line), so that every error names the
// same place ("cmg_step.yaml:12:5", "--set plant.model"). Participants and the read-only tools
// (`cosim inspect`, `cosim echo`) all go through here.
#include "cosim/core/scenario.hpp"
#include "cosim/types/protocol_types.hpp"

namespace cosim {

Scenario scenario_of(const RunConfig& config);  // throws ScenarioError

}  // namespace cosim
