#pragma once
// Runs scenarios for a study as real co-simulations (`cosim run` in a child process, exactly as
// a user would) and gives back their run directories; writes tables and gnuplot PNGs.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cosim/core/csv_signal_file.hpp"

namespace cosim {

class StudyRunner {
 public:
  // `out_dir`: where the runs and the study's files go. `dds`: vendor for the runs.
  StudyRunner(std::string out_dir, std::string dds);

  // Runs deploy/scenarios/<scenario>.yaml with overrides into out_dir/<run_name>.
  // Throws std::runtime_error with cosim's output when the run does not complete.
  std::string run(const std::string& run_name, const std::string& scenario,
                  const std::vector<std::string>& sets) const;

  // deploy/scenarios/<scenario>.yaml, for the studies that run `cosim sweep` (sweep_command.hpp).
  std::string scenario_path(const std::string& scenario) const {
    return scenario_dir_ + "/" + scenario + ".yaml";
  }
  const std::string& dds() const { return dds_; }

  static nlohmann::json manifest(const std::string& run_dir);
  static CsvTable signal(const std::string& run_dir, const std::string& name);
  const std::string& out_dir() const { return out_dir_; }
  std::string path(const std::string& file) const { return out_dir_ + "/" + file; }
  void write_file(const std::string& file, const std::string& text) const;
  // Runs gnuplot on `script` (which must `set output` itself). Throws on failure.
  void gnuplot(const std::string& script_file, const std::string& script) const;

 private:
  std::string out_dir_;
  std::string dds_;
  std::string bin_dir_;
  std::string scenario_dir_;
};

}  // namespace cosim
