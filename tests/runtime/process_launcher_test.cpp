// ProcessLauncher::use_batch_scheduling (issue 12): the children it starts afterwards run under
// SCHED_BATCH, and the others keep the policy of the launching process. The child is a real
// `cat /proc/self/stat`: field 41 of that line is the policy the kernel gives the process.
#include "cosim/orchestrator/process_launcher.hpp"

#include <gtest/gtest.h>
#include <sched.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace {

namespace fs = std::filesystem;

// The policy field of the `cat` child's own /proc/self/stat, as it wrote it into its log.
int policy_of_child(bool batch) {
  const fs::path dir = fs::temp_directory_path() / ("launcher_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path log = dir / (batch ? "batch.log" : "normal.log");
  {
    cosim::ProcessLauncher launcher;
    if (batch) launcher.use_batch_scheduling();
    launcher.start("cat", "/bin/cat", {"/proc/self/stat"}, log.string());
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!launcher.all_exited() && std::chrono::steady_clock::now() < deadline) {
      launcher.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_TRUE(launcher.all_exited());
  }
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  fs::remove_all(dir);
  // Fields after the command name (field 2, in parentheses, may hold spaces): field 3 onwards.
  const auto close = line.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  for (int i = 3; i <= 41; ++i)
    if (!(rest >> field)) return -1;
  return std::stoi(field);
}

TEST(ProcessLauncher, StartsChildrenUnderSchedBatchWhenAsked) {
  EXPECT_EQ(policy_of_child(true), SCHED_BATCH);
}

TEST(ProcessLauncher, ChildrenKeepTheLaunchersPolicyOtherwise) {
  EXPECT_EQ(policy_of_child(false), sched_getscheduler(0));
}

}  // namespace
