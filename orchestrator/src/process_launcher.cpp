#include "cosim/orchestrator/process_launcher.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace cosim {

ProcessLauncher::~ProcessLauncher() { stop_all(std::chrono::milliseconds(2000)); }

const ChildProcess& ProcessLauncher::start(const std::string& name, const std::string& executable,
                                           const std::vector<std::string>& args,
                                           const std::string& log_path) {
  if (access(executable.c_str(), X_OK) != 0)
    throw std::runtime_error("participant '" + name + "': executable not found: " + executable);
  std::vector<std::string> argv_s{executable};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create " + log_path + ": " + std::strerror(errno));
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(fd);
    throw std::runtime_error("fork failed: " + std::string(std::strerror(errno)));
  }
  if (pid == 0) {
    // Child: die with the orchestrator, own process group for clean signalling.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);
    setpgid(0, 0);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    signal(SIGINT, SIG_IGN);  // Ctrl-C goes to the orchestrator, which ends the run in order
    execv(executable.c_str(), argv.data());
    _exit(127);
  }
  close(fd);
  children_.push_back(ChildProcess{name, pid, log_path, false, 0});
  return children_.back();
}

std::vector<ChildProcess> ProcessLauncher::poll() {
  std::vector<ChildProcess> out;
  for (auto& c : children_) {
    if (c.exited) continue;
    int status = 0;
    const pid_t r = waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) {
      c.exited = true;
      c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      out.push_back(c);
    }
  }
  return out;
}

bool ProcessLauncher::all_exited() const {
  for (const auto& c : children_)
    if (!c.exited) return false;
  return true;
}

void ProcessLauncher::kill_child(const std::string& name) {
  for (auto& c : children_)
    if (c.name == name && !c.exited) kill(c.pid, SIGKILL);
}

void ProcessLauncher::stop_all(std::chrono::milliseconds grace) {
  auto wait_all = [&](std::chrono::milliseconds limit) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (true) {
      poll();
      if (all_exited() || std::chrono::steady_clock::now() >= deadline) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  };
  wait_all(grace);
  for (auto& c : children_)
    if (!c.exited) kill(c.pid, SIGTERM);
  wait_all(grace);
  for (auto& c : children_)
    if (!c.exited) kill(c.pid, SIGKILL);
  wait_all(std::chrono::milliseconds(2000));
}

std::string last_line_of(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace cosim
