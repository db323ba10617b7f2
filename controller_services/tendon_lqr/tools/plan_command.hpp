#pragma once
// `tendon_design plan`: the time-optimal plan of AI Memo 617 chapters 3-4 (bounded conjugate
// gradient on the reduced model, free final time) to one target, printed as one JSON object.
#include <CLI/CLI.hpp>

namespace cosim {

// Adds the `plan` subcommand; its callback writes its exit status (0 ok, 1 failed) to *exit_code.
void register_plan_command(CLI::App& app, int* exit_code);

}  // namespace cosim
