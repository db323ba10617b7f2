#pragma once
// `tendon_design table --out DIR [--partition 15:1,45:8] [--umax 4.4] [--k 7] [--rho 0.2]
// [--method fast|memo]`: the chapter 6 tables of AI Memo 617 as files, DIR/trajectory_table.json
// (section 6.2: the straight-line profiles of figure 6-3 for the first-quadrant region centers)
// and DIR/gain_table.json (section 6.3: G per region of quadrants 1-2 and the upright G), and a
// summary on stdout.
#include <CLI/CLI.hpp>

namespace cosim {

// Adds the `table` subcommand; its callback writes 0 (ok), 1 (failed) or 2 (bad input).
void register_table_command(CLI::App& app, int* exit_code);

}  // namespace cosim
