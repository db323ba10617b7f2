#include "cosim/orchestrator/run_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cosim/core/recording_format.hpp"
#include "cosim/core/service_catalog.hpp"
#include "cosim/core/step_graph.hpp"

namespace fs = std::filesystem;

namespace cosim {
namespace {

constexpr const char* kLockFile = "run.lock";
constexpr const char* kManifestTmp = "manifest.json.tmp";

std::string errno_text() { return std::strerror(errno); }

std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

// Writes all of `text` at offset 0 of `fd`; false (errno set) on the first failing write.
bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n =
        ::pwrite(fd, text.data() + done, text.size() - done, static_cast<off_t>(done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the rename is done; only its durability across a crash is at stake
  ::fsync(fd);
  ::close(fd);
}

// A name a run's run.json may list: inside the directory, never upwards or absolute.
bool is_run_file_name(const std::string& name) {
  const fs::path p(name);
  if (name.empty() || p.is_absolute()) return false;
  for (const auto& part : p)
    if (part == ".." || part == ".") return false;
  return name != kLockFile;
}

}  // namespace

RunDirectory::RunDirectory(const std::string& out_dir, const fs::path& default_dir,
                           const std::string& run_id, const std::vector<std::string>& files) {
  std::error_code ec;
  if (out_dir.empty()) {
    fs::create_directories(default_dir.parent_path(), ec);
    if (ec)
      throw RunDirectoryRefused("cannot create run directory " +
                                default_dir.parent_path().string() + ": " + ec.message());
    // mkdir fails when the name exists, whoever made it: the first free name is ours alone.
    for (int n = 1; dir_.empty(); ++n) {
      const fs::path candidate =
          n == 1 ? default_dir : fs::path(default_dir.string() + "-" + std::to_string(n));
      if (::mkdir(candidate.c_str(), 0755) == 0)
        dir_ = candidate;
      else if (errno != EEXIST || n >= 1000)
        throw RunDirectoryRefused("cannot create run directory " + candidate.string() + ": " +
                                  errno_text());
    }
  } else {
    dir_ = out_dir;
    fs::create_directories(dir_, ec);
    if (ec)
      throw RunDirectoryRefused("cannot create run directory " + dir_.string() + ": " +
                                ec.message());
  }
  // A directory no run of ours used has none of run.lock, run.json, manifest.json: whatever it
  // holds under the names this run writes (scenario.yaml included) is somebody else's.
  const bool had_lock = fs::exists(dir_ / kLockFile);
  const bool used_by_us =
      had_lock || fs::exists(dir_ / "run.json") || fs::exists(dir_ / "manifest.json");
  try {
    lock(run_id);
    if (!used_by_us) refuse_files_not_ours(files);
    clear_previous_run();
    refuse_files_not_ours(files);
    fs::create_directories(dir_ / "logs", ec);
    if (ec)
      throw RunDirectoryWriteError("cannot create " + (dir_ / "logs").string() + ": " +
                                   ec.message());
    reserve_manifest();
  } catch (...) {
    // A refused directory is left as it was found: without our lock file, the next run does
    // not take it for one of ours. Only while we hold it: another run's is never touched.
    if (!had_lock && lock_fd_ >= 0) ::unlink((dir_ / kLockFile).c_str());
    release();  // no destructor runs for a constructor that throws
    throw;
  }
}

RunDirectory::~RunDirectory() { release(); }

void RunDirectory::release() {
  if (manifest_reserved_) ::unlink((dir_ / kManifestTmp).c_str());
  manifest_reserved_ = false;
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
  lock_fd_ = -1;
}

void RunDirectory::lock(const std::string& run_id) {
  const fs::path path = dir_ / kLockFile;
  // O_CLOEXEC: the participants must not inherit the lock and keep the directory after us.
  lock_fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw RunDirectoryRefused("cannot create " + path.string() + ": " + errno_text());
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::string holder = "another run";
    try {
      const auto j = nlohmann::json::parse(std::ifstream(path));
      holder = "run '" + j.at("run_id").get<std::string>() + "' (pid " +
               std::to_string(j.at("pid").get<int>()) + " on host " +
               j.at("host").get<std::string>() + ")";
    } catch (const std::exception&) {
      // Its holder has not written its name yet (or it is not ours): say what we know.
    }
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (err == EWOULDBLOCK)
      throw RunDirectoryRefused("run directory " + dir_.string() + " is in use by " + holder +
                                "; choose another --out");
    throw RunDirectoryRefused("cannot lock " + path.string() + ": " + std::strerror(err));
  }
  const nlohmann::json holder = {
      {"run_id", run_id}, {"pid", static_cast<int>(getpid())}, {"host", host_name()}};
  const std::string text = holder.dump() + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 || !write_all(lock_fd_, text))
    throw RunDirectoryWriteError("cannot write " + path.string() + ": " + errno_text());
}

void RunDirectory::clear_previous_run() const {
  const fs::path run_json = dir_ / "run.json";
  const fs::path scenario_yaml = dir_ / "scenario.yaml";
  std::vector<std::string> files;
  bool listed = false;
  try {
    if (fs::exists(run_json)) {
      const auto j = nlohmann::json::parse(std::ifstream(run_json));
      if (j.contains("files")) {
        files = j.at("files").get<std::vector<std::string>>();
        listed = true;
      }
    }
    // A run of an older cosim lists no files: its resolved scenario says what it wrote. Only
    // beside its run.json or manifest: a scenario.yaml alone is a user's (cosim run
    // scenario.yaml --out .), refused before this (refuse_files_not_ours).
    if (!listed && fs::exists(scenario_yaml) &&
        (fs::exists(run_json) || fs::exists(dir_ / "manifest.json"))) {
      std::ifstream in(scenario_yaml);
      const std::string text((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
      files = run_files(parse_scenario(text, scenario_yaml.string(), {}), true);
      listed = true;
    }
  } catch (const std::exception& e) {
    throw RunDirectoryRefused("run directory " + dir_.string() +
                              " holds a previous run whose files cannot be told (" + e.what() +
                              "): remove them or choose another --out");
  }
  if (!listed && (fs::exists(run_json) || fs::exists(dir_ / "manifest.json")))
    throw RunDirectoryRefused("run directory " + dir_.string() +
                              " holds a previous run whose files cannot be told (no run.json "
                              "file list, no scenario.yaml): remove them or choose another --out");
  // The manifest first and run.json last: interrupted half-way, the directory never shows a
  // manifest beside missing files, and still lists what is left to clear.
  files.insert(files.begin(), {"manifest.json", kManifestTmp, "scenario.yaml", "scenario.yaml.tmp",
                               "run.json.tmp"});
  files.push_back("run.json");
  for (const auto& f : files) {
    if (!is_run_file_name(f)) continue;
    std::error_code ec;
    fs::remove(dir_ / f, ec);
    if (ec)
      throw RunDirectoryRefused("cannot remove " + (dir_ / f).string() +
                                " of the previous run: " + ec.message());
  }
}

void RunDirectory::refuse_files_not_ours(const std::vector<std::string>& files) const {
  // A previous run's files are gone by now: whatever of ours is still there, nobody listed.
  std::vector<std::string> ours = files;
  ours.insert(ours.end(), {"scenario.yaml", "manifest.json", "run.json"});
  for (const auto& f : ours) {
    std::error_code ec;
    if (is_run_file_name(f) && fs::symlink_status(dir_ / f, ec).type() != fs::file_type::not_found)
      throw RunDirectoryRefused("run directory " + dir_.string() + " holds " + f +
                                ", which no run of ours listed (no run.json names it): this run "
                                "would overwrite it; move it or choose another --out");
  }
}

void RunDirectory::reserve_manifest() {
  const fs::path path = dir_ / kManifestTmp;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RunDirectoryWriteError("cannot write " + path.string() + ": " + errno_text());
  manifest_reserved_ = true;
  const int err = ::posix_fallocate(fd, 0, static_cast<off_t>(kManifestReserveBytes));
  ::close(fd);
  if (err != 0)
    throw RunDirectoryWriteError("cannot reserve " + std::to_string(kManifestReserveBytes / 1024) +
                                 " KiB for manifest.json in " + dir_.string() + ": " +
                                 std::strerror(err));
}

void RunDirectory::write_file(const std::string& name, const std::string& text) const {
  const fs::path path = dir_ / name;
  const fs::path tmp = dir_ / (name + ".tmp");
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RunDirectoryWriteError("cannot write " + path.string() + ": " + errno_text());
  const bool ok = write_all(fd, text) && ::fsync(fd) == 0;
  const int err = errno;
  if (::close(fd) != 0 || !ok || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(ok ? errno : err);
    ::unlink(tmp.c_str());
    throw RunDirectoryWriteError("cannot write " + path.string() + ": " + why);
  }
}

void RunDirectory::write_manifest(const std::string& text) {
  const fs::path path = dir_ / "manifest.json";
  const fs::path tmp = dir_ / kManifestTmp;
  // Into the reserved blocks: no O_TRUNC, which would give them back to a full disk.
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  bool ok = fd >= 0 && write_all(fd, text) &&
            ::ftruncate(fd, static_cast<off_t>(text.size())) == 0 && ::fsync(fd) == 0;
  int err = errno;
  if (fd >= 0 && ::close(fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (ok && ::rename(tmp.c_str(), path.c_str()) != 0) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    ::unlink(tmp.c_str());
    manifest_reserved_ = false;
    throw RunDirectoryWriteError("cannot write " + path.string() + ": " + std::strerror(err));
  }
  manifest_reserved_ = false;
  sync_directory(dir_);
}

std::vector<std::string> run_files(const Scenario& scenario, bool launched) {
  std::vector<std::string> files;
  for (const auto& p : scenario.participants) {
    const ServiceSpec* s = find_service(p.service);
    if (!s || !s->records_signals) continue;
    const RecordingFormats formats = recording_formats(p.settings);
    if (formats.csv)
      for (const auto& signal : recorded_signals(scenario, p)) files.push_back(signal + ".csv");
    if (formats.mcap) files.push_back(kMcapRecordingFile);
  }
  if (launched)
    for (const auto& p : scenario.participants) files.push_back("logs/" + p.name + ".log");
  return files;
}

std::optional<nlohmann::json> read_json_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace cosim
