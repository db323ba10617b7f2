#include "cosim/core/csv_signal_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cosim/core/duration.hpp"

namespace cosim {

CsvSignalFile::CsvSignalFile(const std::string& path, const std::vector<std::string>& fields)
    : path_(path), columns_(fields.size()) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW,
               0644);  // never through a link
  if (fd_ < 0) throw CsvWriteError("cannot write " + path + ": " + std::strerror(errno));
  pending_ = "step,t";
  for (const auto& name : fields) pending_ += "," + name;
  pending_ += '\n';
}

CsvSignalFile::~CsvSignalFile() {
  try {
    flush();
  } catch (const CsvWriteError&) {
    // Already reported by the flush or sync that failed first; the file ends with a whole row.
  }
  ::close(fd_);
}

void CsvSignalFile::write_row(StepIndex step, SimTimeNs t_ns, const std::vector<double>& values) {
  if (values.size() != columns_)
    throw std::logic_error(path_ + ": row with " + std::to_string(values.size()) +
                           " values, header has " + std::to_string(columns_));
  append_csv_row(pending_, step, t_ns, values);
  ++rows_pending_;
}

void append_csv_row(std::string& out, StepIndex step, SimTimeNs t_ns,
                    const std::vector<double>& values) {
  out += std::to_string(step);
  out += ',';
  out += format_seconds(t_ns);
  // to_chars with a precision is specified as printf's "%.17g" (the same characters, so the
  // same bytes as before), but without the locale and stdio machinery, which the recorder
  // would otherwise go through for every value of every row.
  char num[40];
  for (double v : values) {
    num[0] = ',';
    const auto r = std::to_chars(num + 1, num + sizeof(num), v, std::chars_format::general, 17);
    out.append(num, r.ptr);
  }
  out += '\n';
}

void CsvSignalFile::fail(const std::string& what) {
  error_ = "cannot write " + path_ + ": " + what + " (the file keeps its first " +
           std::to_string(rows_on_disk_) + " rows, each whole)";
  throw CsvWriteError(error_);
}

void CsvSignalFile::flush() {
  if (!error_.empty()) throw CsvWriteError(error_);
  std::size_t written = 0;
  while (written < pending_.size()) {
    const ssize_t n = ::pwrite(fd_, pending_.data() + written, pending_.size() - written,
                               committed_ + static_cast<std::int64_t>(written));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "nothing written";
      // Keep the rows that made it whole; cut the torn one after the last newline written.
      const std::size_t nl = written > 0 ? pending_.rfind('\n', written - 1) : std::string::npos;
      const std::size_t keep = nl == std::string::npos ? 0 : nl + 1;
      const auto lines = std::count(pending_.begin(), pending_.begin() + keep, '\n');
      const bool header_here = committed_ == 0 && keep > 0;  // the first line is the header
      if (::ftruncate(fd_, committed_ + static_cast<std::int64_t>(keep)) != 0)
        fail(why + "; cutting back to the last complete row failed too: " + std::strerror(errno));
      committed_ += static_cast<std::int64_t>(keep);
      rows_on_disk_ += lines - (header_here ? 1 : 0);
      fail(why);
    }
    written += static_cast<std::size_t>(n);
  }
  committed_ += static_cast<std::int64_t>(pending_.size());
  rows_on_disk_ += rows_pending_;
  rows_pending_ = 0;
  pending_.clear();
}

void CsvSignalFile::sync() {
  flush();
  if (::fsync(fd_) != 0) fail(std::strerror(errno));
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
