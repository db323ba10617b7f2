#pragma once
// A run id names the run's DDS partition (topics::partition). Partition names are matched as
// patterns by both vendors (`*`, `?`, `[...]`, `\`), so an id used verbatim could reach other
// runs: every place an id enters (cosim orchestrate --run, a service's --run, cosim swap, the
// generated id) checks it here first.
#include <optional>
#include <string>

#include "cosim/core/scenario.hpp"  // kRunIdBound, the IDL bound of run_id

namespace cosim {

// Why `id` is not a valid run id, or nullopt if it is: 1-kRunIdBound (64) letters, digits, `_`,
// `-`, `.`, not starting with `-` (it would read as an option in the printed command lines).
// tests/runtime/run_id_test.cpp checks kRunIdBound against the wire's bound (wire_fields.hpp).
std::optional<std::string> run_id_problem(const std::string& id);

// For the command lines: prints `error: <problem>` (one line, stderr) and returns false when `id`
// is not a valid run id; the caller exits with 2.
bool check_run_id(const std::string& id);

}  // namespace cosim
