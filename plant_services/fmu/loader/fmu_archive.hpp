#pragma once
// An .fmu is a zip archive (FMI 2.0 section 2.3): modelDescription.xml at its root, the shared
// libraries under binaries/<platform>/. Read one entry without unpacking (what `cosim validate`
// needs), or unpack everything into a private directory that lives as long as the object (what
// dlopen needs: a file on disk). Errors are std::runtime_error, one line naming the file.
#include <string>

namespace cosim::fmu {

// The bytes of `entry` in the archive at `fmu_path`.
std::string read_archive_entry(const std::string& fmu_path, const std::string& entry);

// The archive unpacked into a fresh mkdtemp directory under $TMPDIR (or /tmp), removed with
// the object. Entries that would land outside it (absolute, "..") are refused.
class UnpackedArchive {
 public:
  explicit UnpackedArchive(const std::string& fmu_path);
  ~UnpackedArchive();
  UnpackedArchive(const UnpackedArchive&) = delete;
  UnpackedArchive& operator=(const UnpackedArchive&) = delete;

  const std::string& dir() const noexcept { return dir_; }

 private:
  std::string dir_;
};

}  // namespace cosim::fmu
