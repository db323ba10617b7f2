#pragma once
// The network test bed (deploy/netns/testbed) for tests: a bed of a name of its own (so a test
// never touches another's), taken down when the test ends, even when an assertion fails.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <string>

#include "run_helpers.hpp"

namespace cosim::testing {

inline std::string testbed() { return source_dir() + "/deploy/netns/testbed"; }

// Whether namespaces can be made here (root, iproute2, ethtool); why not, in `why`.
inline bool can_make_namespaces(std::string& why) {
  if (geteuid() != 0) return why = "needs root for network namespaces", false;
  if (run_command("sh -c 'command -v ethtool'").exit_code != 0)
    return why = "ethtool missing", false;
  const std::string probe = "cosimprobe" + std::to_string(getpid());
  if (run_command("ip netns add " + probe + " && ip netns del " + probe).exit_code != 0)
    return why = "ip netns add is not permitted", false;
  return true;
}

class Testbed {
 public:
  explicit Testbed(std::string name) : name_(std::move(name)) {}
  ~Testbed() { run_command(testbed() + " down --name " + name_); }
  Testbed(const Testbed&) = delete;
  Testbed& operator=(const Testbed&) = delete;
  CommandResult run(const std::string& args) const {
    return run_command("env COSIM_BIN_DIR=" + bin_dir() + " " + testbed() + " " + args +
                       " --name " + name_);
  }
  nlohmann::json rtt(int a, int b) const {
    const auto r = run("rtt " + std::to_string(a) + " " + std::to_string(b) + " --count 40");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return nlohmann::json::parse(r.output.substr(r.output.find('{')));
  }
  // `command` run on host k (a shell command line).
  CommandResult on_host(int k, const std::string& command, int timeout_s = 180) const {
    return run_command("ip netns exec " + ns(k) + " " + command, timeout_s);
  }
  std::string ns(int k) const { return name_ + "-h" + std::to_string(k); }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

inline int namespaces_named(const std::string& name) {
  return std::stoi(
      run_command("ip netns list | awk '{print $1}' | grep -c '^" + name + "-' || true").output);
}

}  // namespace cosim::testing
