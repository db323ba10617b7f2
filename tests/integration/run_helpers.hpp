#pragma once
// Helpers for tests that launch real `cosim` processes (no DDS in the test process itself).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cosim::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout + stderr
};

std::string bin_dir();                          // $COSIM_BIN_DIR
std::string source_dir();                       // $COSIM_SOURCE_DIR
std::string scenario(const std::string& name);  // deploy/scenarios/NAME.yaml
// A fresh directory for this test (removed first if present).
std::string scratch_dir(const std::string& name);
// Runs a shell command line with a hard timeout (coreutils `timeout`), capturing its output.
CommandResult run_command(const std::string& command_line, int timeout_s = 180);
CommandResult run_cosim(const std::vector<std::string>& args, int timeout_s = 180);
std::string read_file(const std::string& path);
nlohmann::json read_manifest(const std::string& run_dir);
// PIDs of live processes whose command line contains `needle` (e.g. a run id).
std::vector<int> processes_matching(const std::string& needle);
std::vector<std::string> lines_of(const std::string& text);

}  // namespace cosim::testing
