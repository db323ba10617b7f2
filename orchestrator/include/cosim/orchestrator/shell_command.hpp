#pragma once
// Running a command line and capturing its output (bench and studies run `cosim run`,
// `cosim_pingpong` and gnuplot as child processes), and finding the binaries next to us.
#include <string>

namespace cosim {

struct ShellResult {
  int exit_code = -1;  // 128 + signal when killed by one
  std::string output;
};

// Runs `command` with /bin/sh; stderr is captured too unless merge_stderr is false.
// Throws std::runtime_error when the shell cannot be started.
ShellResult run_shell(const std::string& command, bool merge_stderr = true);

// `s` quoted for /bin/sh ('...' with every ' written as '\'').
std::string shell_quoted(const std::string& s);

// The directory of the running executable (<build>/bin).
std::string executable_dir();

}  // namespace cosim
