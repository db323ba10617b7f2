#include "cosim/orchestrator/gnuplot.hpp"

#include <fstream>
#include <stdexcept>

#include "cosim/orchestrator/shell_command.hpp"

namespace cosim {

std::string gnuplot_string(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

void run_gnuplot(const std::string& script_file, const std::string& script) {
  {
    std::ofstream out(script_file);
    out << script;
    if (!out.flush()) throw std::runtime_error("cannot write " + script_file);
  }
  const ShellResult r = run_shell("gnuplot " + shell_quoted(script_file));
  if (r.exit_code != 0)
    throw std::runtime_error("gnuplot failed on " + script_file + ":\n" + r.output);
}

}  // namespace cosim
