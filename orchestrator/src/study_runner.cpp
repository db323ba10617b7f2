#include "cosim/orchestrator/study_runner.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace cosim {
namespace {

int run_shell(const std::string& cmd, std::string* output) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) throw std::runtime_error("cannot run: " + cmd);
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) *output += buf.data();
  const int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace

StudyRunner::StudyRunner(std::string out_dir, std::string dds)
    : out_dir_(std::move(out_dir)), dds_(std::move(dds)) {
  bin_dir_ = fs::canonical("/proc/self/exe").parent_path().string();
  // Scenarios next to the binaries (<build>/deploy), else the source tree's.
  scenario_dir_ = (fs::path(bin_dir_) / ".." / "deploy" / "scenarios").lexically_normal().string();
  fs::create_directories(out_dir_);
}

std::string StudyRunner::run(const std::string& run_name, const std::string& scenario,
                             const std::vector<std::string>& sets) const {
  const std::string dir = out_dir_ + "/" + run_name;
  std::string cmd = quoted(bin_dir_ + "/cosim") + " run " +
                    quoted(scenario_dir_ + "/" + scenario + ".yaml") + " --quiet --dds " + dds_ +
                    " --out " + quoted(dir);
  for (const auto& s : sets) cmd += " --set " + quoted(s);
  std::string out;
  std::fprintf(stderr, "[study] %s\n", run_name.c_str());
  const int code = run_shell(cmd, &out);
  if (code != 0)
    throw std::runtime_error("run " + run_name + " failed (exit " + std::to_string(code) +
                             "):\n" + out);
  return dir;
}

nlohmann::json StudyRunner::manifest(const std::string& run_dir) {
  std::ifstream in(run_dir + "/manifest.json");
  if (!in) throw std::runtime_error("no manifest in " + run_dir);
  return nlohmann::json::parse(in);
}

CsvTable StudyRunner::signal(const std::string& run_dir, const std::string& name) {
  return read_csv_table(run_dir + "/" + name + ".csv");
}

void StudyRunner::write_file(const std::string& file, const std::string& text) const {
  std::ofstream(path(file)) << text;
}

void StudyRunner::gnuplot(const std::string& script_file, const std::string& script) const {
  write_file(script_file, script);
  std::string out;
  if (run_shell("gnuplot " + quoted(path(script_file)), &out) != 0)
    throw std::runtime_error("gnuplot failed on " + path(script_file) + ":\n" + out);
}

}  // namespace cosim
