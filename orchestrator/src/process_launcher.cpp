#include "cosim/orchestrator/process_launcher.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace cosim {

namespace {

// Writes all of `data` to `fd`; false (errno set) on the first failing write.
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

ProcessLauncher::~ProcessLauncher() {
  stop_all(std::chrono::milliseconds(2000));
  stop_pump();
}

const ChildProcess& ProcessLauncher::start(const std::string& name, const std::string& executable,
                                           const std::vector<std::string>& args,
                                           const std::string& log_path,
                                           const std::vector<std::string>& prefix,
                                           const std::vector<std::string>& environment) {
  // Behind a prefix (ssh, ip netns exec) the executable may be another machine's path.
  if (prefix.empty() && access(executable.c_str(), X_OK) != 0)
    throw std::runtime_error("participant '" + name + "': executable not found: " + executable);
  std::vector<std::string> argv_s = prefix;
  if (!prefix.empty() && !environment.empty()) {
    argv_s.push_back("env");
    argv_s.insert(argv_s.end(), environment.begin(), environment.end());
  }
  argv_s.push_back(executable);
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The child's environment, built before fork (the child of a threaded process may only make
  // async-signal-safe calls, which setenv is not).
  std::vector<std::string> env_s = environment;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    const std::string var = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const auto& v : environment) replaced = replaced || v.substr(0, v.find('=')) == var;
    if (!replaced) env_s.push_back(entry);
  }
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  if (!pump_thread_.joinable()) {
    if (pipe2(wake_, O_CLOEXEC) != 0)
      throw std::runtime_error("pipe failed: " + std::string(std::strerror(errno)));
    pump_thread_ = std::thread([this] { pump(); });
  }
  const int log_fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0)
    throw std::runtime_error("cannot create " + log_path + ": " + std::strerror(errno));
  int out[2];
  if (pipe2(out, O_CLOEXEC) != 0) {
    close(log_fd);
    throw std::runtime_error("pipe failed: " + std::string(std::strerror(errno)));
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(log_fd);
    close(out[0]);
    close(out[1]);
    throw std::runtime_error("fork failed: " + std::string(std::strerror(errno)));
  }
  if (pid == 0) {
    // Child: die with the orchestrator, own process group for clean signalling.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);
    setpgid(0, 0);
    if (batch_) {
      const sched_param normal{0};
      sched_setscheduler(0, SCHED_BATCH, &normal);  // a plain system call: safe after fork
    }
    dup2(out[1], STDOUT_FILENO);  // dup2 clears O_CLOEXEC on the copies
    dup2(out[1], STDERR_FILENO);
    signal(SIGINT, SIG_IGN);  // Ctrl-C goes to the orchestrator, which ends the run in order
    // A child still finishing when the orchestrator (and the log's reader) is gone gets EPIPE
    // on its output, not a signal that would cut its own last writes short.
    signal(SIGPIPE, SIG_IGN);
    if (prefix.empty())
      execve(executable.c_str(), argv.data(), envp.data());
    else
      execvp(argv[0], argv.data());  // the prefix's program, found on PATH
    _exit(127);
  }
  close(out[1]);
  {
    std::lock_guard<std::mutex> lock(mu_);
    logs_.push_back(LogStream{out[0], log_fd, log_path, ""});
  }
  const char wake = 1;
  (void)!::write(wake_[1], &wake, 1);
  children_.push_back(ChildProcess{name, pid, log_path, false, 0});
  return children_.back();
}

void ProcessLauncher::pump() {
  std::array<char, 65536> buf;
  while (true) {
    std::vector<pollfd> fds{{wake_[0], POLLIN, 0}};
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (quit_) return;
      for (const auto& l : logs_)
        if (l.pipe_fd >= 0) fds.push_back({l.pipe_fd, POLLIN, 0});
    }
    if (::poll(fds.data(), fds.size(), -1) < 0 && errno != EINTR) return;
    if (fds[0].revents) (void)!::read(wake_[0], buf.data(), buf.size());
    for (std::size_t i = 1; i < fds.size(); ++i) {
      if (!fds[i].revents) continue;
      const ssize_t n = ::read(fds[i].fd, buf.data(), buf.size());
      if (n < 0 && errno == EINTR) continue;
      std::lock_guard<std::mutex> lock(mu_);
      for (auto& l : logs_) {
        if (l.pipe_fd != fds[i].fd) continue;
        if (n > 0) {
          // After a failed write the rest is read and dropped: the child must not block.
          if (l.error.empty() && !write_all(l.log_fd, buf.data(), static_cast<std::size_t>(n)))
            l.error = "cannot write " + l.path + ": " + std::strerror(errno);
          break;
        }
        // End of the child's output (it exited): the log is complete once it is closed.
        if (::close(l.log_fd) != 0 && l.error.empty())
          l.error = "cannot write " + l.path + ": " + std::strerror(errno);
        ::close(l.pipe_fd);
        l.pipe_fd = l.log_fd = -1;
        log_closed_.notify_all();
        break;
      }
    }
  }
}

void ProcessLauncher::wait_log_complete(const std::string& path, std::chrono::milliseconds limit) {
  std::unique_lock<std::mutex> lock(mu_);
  log_closed_.wait_for(lock, limit, [&] {
    for (const auto& l : logs_)
      if (l.path == path && l.pipe_fd >= 0) return false;
    return true;
  });
}

void ProcessLauncher::stop_pump() {
  if (!pump_thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mu_);
    quit_ = true;
  }
  const char wake = 1;
  (void)!::write(wake_[1], &wake, 1);
  pump_thread_.join();
  for (auto& l : logs_)
    if (l.pipe_fd >= 0) {
      ::close(l.pipe_fd);
      ::close(l.log_fd);
    }
  ::close(wake_[0]);
  ::close(wake_[1]);
}

std::vector<std::string> ProcessLauncher::write_errors() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<std::string> out;
  for (const auto& l : logs_)
    if (!l.error.empty()) out.push_back(l.error);
  return out;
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
      // Its last lines may still be in the pipe; callers quote the log's tail.
      wait_log_complete(c.log_path, std::chrono::milliseconds(2000));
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

std::string ProcessLauncher::last_words(const ChildProcess& c) const {
  const std::string tail = last_line_of(c.log_path);
  return tail.empty() ? "" : "its log ends: " + tail;
}

std::string last_line_of(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace cosim
