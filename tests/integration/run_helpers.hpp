#pragma once
// Helpers for tests that launch real `cosim` processes (no DDS in the test process itself).
#include <sys/types.h>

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
// The manifest's events of one kind ("swap", "failover", ...), in order.
std::vector<nlohmann::json> events_of_kind(const nlohmann::json& manifest, const std::string& kind);
// Column `shadow` of a per-instance recording (a role with standbys), one entry per row.
std::vector<int> shadow_column(const std::string& csv);
// A GoogleTest failure unless both files exist and are byte-identical (cmp), naming them.
void expect_same_file(const std::string& a, const std::string& b);

// Background processes (for tests that act on a run while it goes on).
// `exe args...` started in the background, stdout and stderr to `log`, optionally in `cwd`.
pid_t start_background(const std::string& exe, const std::vector<std::string>& args,
                       const std::string& log, const std::string& cwd = "");
// Waits for `pid` to exit (a test's hard timeout bounds it); its exit code, 128 + signal.
int wait_exit(pid_t pid);
// Waits, with a generous deadline, until `csv` has more than `lines` lines; false on timeout.
bool wait_for_lines(const std::string& csv, std::size_t lines, int timeout_s = 60);
// The run id in DIR/run.json once the orchestrator has written it ("" after 30 s).
std::string wait_for_run_id(const std::string& dir);

}  // namespace cosim::testing
