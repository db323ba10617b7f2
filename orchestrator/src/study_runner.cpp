#include "cosim/orchestrator/study_runner.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "cosim/orchestrator/gnuplot.hpp"
#include "cosim/orchestrator/placement_flags.hpp"
#include "cosim/orchestrator/shell_command.hpp"

namespace fs = std::filesystem;

namespace cosim {
namespace {

// Every word of the command through shell_quoted: an --out such as `it's` or `x'; rm ...` is one
// word, not shell syntax.
std::string quoted(const std::string& s) { return shell_quoted(s); }

}  // namespace

StudyRunner::StudyRunner(std::string out_dir, std::string dds)
    : out_dir_(std::move(out_dir)), dds_(std::move(dds)) {
  bin_dir_ = executable_dir();
  // Scenarios next to the binaries (<build>/deploy), else the source tree's.
  scenario_dir_ = (fs::path(bin_dir_) / ".." / "deploy" / "scenarios").lexically_normal().string();
  fs::create_directories(out_dir_);
}

std::string StudyRunner::run(const std::string& run_name, const std::string& scenario,
                             const std::vector<std::string>& sets) const {
  const std::string dir = out_dir_ + "/" + run_name;
  std::string cmd = quoted(bin_dir_ + "/cosim") + " run " + quoted(scenario_path(scenario)) +
                    " --quiet " + placement_flags(dds_) + " --out " + quoted(dir);
  for (const auto& s : sets) cmd += " --set " + quoted(s);
  std::fprintf(stderr, "[study] %s\n", run_name.c_str());
  const ShellResult r = run_shell(cmd);
  if (r.exit_code != 0)
    throw std::runtime_error("run " + run_name + " failed (exit " + std::to_string(r.exit_code) +
                             "):\n" + r.output);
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
  run_gnuplot(path(script_file), script);
}

}  // namespace cosim
