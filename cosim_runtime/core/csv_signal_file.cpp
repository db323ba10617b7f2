#include "cosim/core/csv_signal_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cosim/core/duration.hpp"

namespace cosim {

CsvSignalFile::CsvSignalFile(const std::string& path, const std::vector<std::string>& fields)
    : path_(path), columns_(fields.size()) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  std::string header = "step,t";
  for (const auto& name : fields) header += "," + name;
  std::fprintf(f_, "%s\n", header.c_str());
}

CsvSignalFile::~CsvSignalFile() {
  if (f_) std::fclose(f_);
}

void CsvSignalFile::write_row(StepIndex step, SimTimeNs t_ns, const std::vector<double>& values) {
  if (values.size() != columns_)
    throw std::logic_error(path_ + ": row with " + std::to_string(values.size()) +
                           " values, header has " + std::to_string(columns_));
  std::fprintf(f_, "%lld,%s", static_cast<long long>(step), format_seconds(t_ns).c_str());
  for (double v : values) std::fprintf(f_, ",%.17g", v);
  std::fputc('\n', f_);
}

void CsvSignalFile::flush() {
  if (std::fflush(f_) != 0)
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

int CsvTable::require_column(const std::string& name) const {
  const int c = column(name);
  if (c < 0) throw std::runtime_error("metrics: column '" + name + "' missing");
  return c;
}

CsvTable read_csv_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty file");
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) t.header.push_back(cell);
  }
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      try {
        row.push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw std::runtime_error(path + ":" + std::to_string(lineno) + ": not a number: " + cell);
      }
    }
    if (row.size() != t.header.size())
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": " +
                               std::to_string(row.size()) + " columns, header has " +
                               std::to_string(t.header.size()));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace cosim
