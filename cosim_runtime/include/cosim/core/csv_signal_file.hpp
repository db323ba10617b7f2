#pragma once
// One recorded signal: SOURCE.PORT.csv with header `step,t,<fields>` and one row per step,
// numbers in round-trip precision (%.17g) and t as exact decimal seconds from integer ns, so
// two runs can be compared byte for byte with cmp.
//
// The file never ends in a torn row, even on a full disk: rows are formatted into a buffer and
// written by flush() at the end of what is on disk; a write that fails part-way (ENOSPC) is cut
// back with ftruncate to the last complete row it wrote before the error is thrown. ftruncate
// to a smaller size frees blocks, so it does not fail for want of space.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/sim_time.hpp"

namespace cosim {

// A write to a recorded file failed: what() names the file, the error and the rows kept.
class CsvWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CsvSignalFile {
 public:
  // Creates (truncates) the file; throws CsvWriteError if it cannot. The header is written
  // with the first flush().
  CsvSignalFile(const std::string& path, const std::vector<std::string>& fields);
  ~CsvSignalFile();  // flushes what it can (errors were reported by flush/sync) and closes
  CsvSignalFile(const CsvSignalFile&) = delete;
  CsvSignalFile& operator=(const CsvSignalFile&) = delete;

  void write_row(StepIndex step, SimTimeNs t_ns, const std::vector<double>& values);
  // Writes the buffered rows whole, or throws CsvWriteError with the file cut back to its last
  // complete row. After a failure every later flush() or sync() throws the same error: the
  // file has a hole from there, so nothing more is appended.
  void flush();
  // flush(), then fsync: some file systems (NFS, quota) report a lost write only here.
  void sync();
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what);

  std::string path_;
  int fd_ = -1;
  std::size_t columns_ = 0;
  std::string pending_;         // formatted rows (and the header) not yet written
  std::int64_t committed_ = 0;  // bytes on disk, ending with a complete row
  std::int64_t rows_on_disk_ = 0;
  std::int64_t rows_pending_ = 0;
  std::string error_;  // the first write error; empty while the file is whole
};

// Appends one row, `step,t,values...\n`, with exactly the characters the file gets (what
// `cosim echo` prints is what the recorder writes).
void append_csv_row(std::string& out, StepIndex step, SimTimeNs t_ns,
                    const std::vector<double>& values);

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
