#pragma once
// The run directory (README, "The run directory"), owned by one run for its whole life:
//
// - Ownership: `run.lock` in the directory is held with flock(LOCK_EX) from start to the last
//   write and names the holder (run id, pid, host); a second run is refused with that name.
//   The lock goes with the process, so a killed run never leaves the directory locked.
// - A fresh default name: runs/<name>-<time>, or with -2, -3, ... when that exists, made with
//   mkdir, which fails if another process made it first: two runs in one second never share.
// - Reuse: a directory that held a run of ours is cleared of the files that run listed in its
//   run.json (`files`; for a run of an older cosim, the files its scenario.yaml implies) before
//   anything is written; other files are left alone. A directory with a run.json or
//   manifest.json whose files cannot be told that way is refused rather than guessed at, and so
//   is one holding a file this run would write that no run of ours listed (a user's own
//   scenario.yaml or CSV is never overwritten).
// - Every write is checked (a short write, fsync or rename that fails throws
//   RunDirectoryWriteError naming the file), and manifest.json is written atomically into space
//   reserved when the run starts, so a disk the run itself filled still takes the manifest.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/core/scenario.hpp"

namespace cosim {

// The directory cannot be used: it is another run's, cannot be created, or holds files of an
// unknown run (bad input: exit 2).
class RunDirectoryRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A write to the directory failed (a full disk, ...): the run's data is incomplete.
class RunDirectoryWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What manifest.json.tmp reserves when the run starts: the demo's (5 participants) is 3.7 KB.
inline constexpr std::size_t kManifestReserveBytes = 64 * 1024;

class RunDirectory {
 public:
  // `out_dir` empty: a new directory `default_dir`, or `default_dir`-N when that exists.
  // Takes the lock for `run_id`, clears a previous run's files and reserves the manifest's
  // space. Throws RunDirectoryRefused or RunDirectoryWriteError.
  // `files`: what this run will write (run_files), checked against files not ours.
  RunDirectory(const std::string& out_dir, const std::filesystem::path& default_dir,
               const std::string& run_id, const std::vector<std::string>& files = {});
  ~RunDirectory();  // releases the lock; drops an unused manifest reservation
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  // Writes `name` (relative to the directory) whole: to a temporary file, fsynced, renamed.
  void write_file(const std::string& name, const std::string& text) const;
  // manifest.json, atomically, into the reserved space (see above).
  void write_manifest(const std::string& text);

 private:
  void lock(const std::string& run_id);
  void release();
  void clear_previous_run() const;
  void refuse_files_not_ours(const std::vector<std::string>& files) const;
  void reserve_manifest();

  std::filesystem::path dir_;
  int lock_fd_ = -1;
  bool manifest_reserved_ = false;
};

// The files a run of `scenario` writes besides the fixed ones (scenario.yaml, run.json,
// manifest.json), as run.json lists them: every recorder's SIGNAL.csv and, when the
// orchestrator launches the participants, logs/NAME.log.
std::vector<std::string> run_files(const Scenario& scenario, bool launched);

// A JSON file of a run directory (manifest.json, run.json): nullopt when it is missing or not
// JSON (a run that has not written it yet, or one cut off while writing).
std::optional<nlohmann::json> read_json_file(const std::filesystem::path& p);

}  // namespace cosim
