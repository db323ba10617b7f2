#pragma once
// One recorded signal: SOURCE.PORT.csv with header `step,t,<fields>` and one row per step,
// numbers in round-trip precision (%.17g) and t as exact decimal seconds from integer ns, so
// two runs can be compared byte for byte with cmp.
#include <cstdio>
#include <string>
#include <vector>

#include "cosim/sim_time.hpp"

namespace cosim {

class CsvSignalFile {
 public:
  CsvSignalFile(const std::string& path, const std::vector<std::string>& fields);
  ~CsvSignalFile();
  CsvSignalFile(const CsvSignalFile&) = delete;
  CsvSignalFile& operator=(const CsvSignalFile&) = delete;

  void write_row(StepIndex step, SimTimeNs t_ns, const std::vector<double>& values);
  void flush();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  std::size_t columns_ = 0;
};

// Reads such a file back (for metrics and tests). Throws std::runtime_error naming the file.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 if absent
  // The column's index; throws std::runtime_error naming it when absent.
  int require_column(const std::string& name) const;
};
CsvTable read_csv_table(const std::string& path);

}  // namespace cosim
