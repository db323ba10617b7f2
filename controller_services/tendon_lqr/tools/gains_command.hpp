#pragma once
// `tendon_design gains`: the regulator design of AI Memo 617 chapter 5 at one set-point, printed
// as one JSON object on stdout (u_f, G, closed-loop eigenvalues, set-point in both angle sets,
// Riccati residual).

#include <CLI/CLI.hpp>

namespace cosim {

// Adds the `gains` subcommand to app. When it is the one given, its callback runs the design
// and writes its exit status (0 ok, 1 design failed, message on stderr) to *exit_code.
void register_gains_command(CLI::App& app, int* exit_code);

}  // namespace cosim
