// tendon_design: off-line design commands for the MIT tendon arm (AI Memo 617, Lim 1981).
// One function per subcommand, each in its own file; main() only wires them.

#include <CLI/CLI.hpp>

#include "gains_command.hpp"
#include "margin_command.hpp"
#include "plan_command.hpp"
#include "table_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Design tools for the tendon-driven arm of MIT AI Memo 617 (SI units)"};
  app.require_subcommand(1);
  int exit_code = 0;
  cosim::register_gains_command(app, &exit_code);
  cosim::register_margin_command(app, &exit_code);
  cosim::register_plan_command(app, &exit_code);
  cosim::register_table_command(app, &exit_code);
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
