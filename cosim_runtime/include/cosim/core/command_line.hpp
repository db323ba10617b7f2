#pragma once
// Command-line parsing with the exit codes the README documents. CLI11_PARSE would exit with
// CLI11's own codes (104-109) and a two-line message; here --help prints and exits 0, and any
// other parse error is one line "error: ..." and the caller's bad-input code.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>
#include <string>

namespace cosim {

// Returns the exit code when the program is to stop (help shown, or a bad command line), nothing
// when it goes on.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv,
                                             int bad_input_code) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --help-all
    std::string message = e.what();
    for (char& c : message)
      if (c == '\n') c = ' ';
    // CLI11 says "A subcommand is required" for a mistyped one: name it and the known ones.
    const auto commands = app.get_subcommands([](const CLI::App*) { return true; });
    if (!commands.empty() && app.get_subcommands().empty() && !app.remaining().empty()) {
      message = "'" + app.remaining().front() + "' is not a command (commands:";
      for (const CLI::App* c : commands) message += " " + c->get_name();
      message += ")";
    }
    // Point at the help of the (sub)command that was being parsed: "cosim run --help".
    std::string command = argc > 0 ? argv[0] : "";
    command = command.substr(command.find_last_of('/') + 1);
    for (const CLI::App* sub = &app; !sub->get_subcommands().empty();) {
      sub = sub->get_subcommands().front();
      command += " " + sub->get_name();
    }
    std::fprintf(stderr, "error: %s (see %s --help)\n", message.c_str(), command.c_str());
    return bad_input_code;
  }
  return std::nullopt;
}

}  // namespace cosim
