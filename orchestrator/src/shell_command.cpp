#include "cosim/orchestrator/shell_command.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace cosim {

ShellResult run_shell(const std::string& command, bool merge_stderr) {
  const std::string cmd = merge_stderr ? command + " 2>&1" : command;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run: " + command);
  ShellResult r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int st = pclose(p);
  r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string executable_dir() {
  return std::filesystem::canonical("/proc/self/exe").parent_path().string();
}

}  // namespace cosim
