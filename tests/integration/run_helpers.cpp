#include "run_helpers.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace fs = std::filesystem;

namespace cosim::testing {

std::string bin_dir() {
  const char* d = std::getenv("COSIM_BIN_DIR");
  return d ? d : COSIM_DEFAULT_BIN_DIR;
}

std::string source_dir() {
  const char* d = std::getenv("COSIM_SOURCE_DIR");
  return d ? d : COSIM_DEFAULT_SOURCE_DIR;
}

std::string scenario(const std::string& name) {
  return source_dir() + "/deploy/scenarios/" + name + ".yaml";
}

std::string scratch_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("cosim_it_" + std::to_string(getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p.string();
}

CommandResult run_command(const std::string& command_line, int timeout_s) {
  const std::string cmd =
      "timeout -k 5 " + std::to_string(timeout_s) + " " + command_line + " 2>&1";
  CommandResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("popen failed: " + cmd);
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int st = pclose(p);
  r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

CommandResult run_cosim(const std::vector<std::string>& args, int timeout_s) {
  std::string cmd = bin_dir() + "/cosim";
  for (const auto& a : args) cmd += " '" + a + "'";
  return run_command(cmd, timeout_s);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json read_manifest(const std::string& run_dir) {
  return nlohmann::json::parse(read_file(run_dir + "/manifest.json"));
}

std::vector<int> processes_matching(const std::string& needle) {
  std::vector<int> out;
  const int self = getpid();
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const int pid = std::stoi(name);
    if (pid == self) continue;
    std::ifstream in(e.path() / "cmdline");
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (auto& c : cmdline)
      if (c == '\0') c = ' ';
    if (cmdline.find(needle) != std::string::npos && cmdline.find("timeout") != 0)
      out.push_back(pid);
  }
  return out;
}

std::vector<nlohmann::json> events_of_kind(const nlohmann::json& manifest,
                                           const std::string& kind) {
  std::vector<nlohmann::json> out;
  for (const auto& e : manifest["events"])
    if (e["kind"] == kind) out.push_back(e);
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line))
    if (!line.empty()) out.push_back(line);
  return out;
}

pid_t start_background(const std::string& exe, const std::vector<std::string>& args,
                       const std::string& log, const std::string& cwd) {
  std::vector<char*> argv{const_cast<char*>(exe.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool wait_for_lines(const std::string& csv, std::size_t lines, int timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    std::ifstream in(csv);
    const auto n =
        std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
    if (static_cast<std::size_t>(n) > lines) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

std::string wait_for_run_id(const std::string& dir) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    std::ifstream in(dir + "/run.json");
    if (in) {
      try {
        return nlohmann::json::parse(in).at("run_id").get<std::string>();
      } catch (const std::exception&) {
        // not written yet
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "";
}

std::vector<int> shadow_column(const std::string& csv) {
  std::vector<int> out;
  const auto lines = lines_of(read_file(csv));
  for (std::size_t k = 1; k < lines.size(); ++k) out.push_back(lines[k].back() == '1' ? 1 : 0);
  return out;
}

void expect_same_file(const std::string& a, const std::string& b) {
  ASSERT_TRUE(std::filesystem::exists(a)) << a;
  ASSERT_TRUE(std::filesystem::exists(b)) << b;
  const auto r = run_command("cmp '" + a + "' '" + b + "'");
  EXPECT_EQ(r.exit_code, 0) << "cmp " << a << " " << b << ": " << r.output;
}

}  // namespace cosim::testing
