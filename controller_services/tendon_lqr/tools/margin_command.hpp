#pragma once
// `tendon_design margin`: the delay margins of the LQR loop at one set-point (delay_margin.hpp),
// printed as one JSON object.
#include <CLI/CLI.hpp>

namespace cosim {

void register_margin_command(CLI::App& app, int* exit_code);

}  // namespace cosim
