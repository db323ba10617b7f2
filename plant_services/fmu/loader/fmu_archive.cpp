#include "fmu_archive.hpp"

#include <zip.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <vector>

namespace cosim::fmu {
namespace {

namespace fs = std::filesystem;

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct FileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};
using Zip = std::unique_ptr<zip_t, ZipCloser>;

Zip open_zip(const std::string& path) {
  if (!fs::exists(path)) throw std::runtime_error("fmu file " + path + " does not exist");
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_RDONLY, &err);
  if (!z) {
    zip_error_t e;
    zip_error_init_with_code(&e, err);
    const std::string why = zip_error_strerror(&e);
    zip_error_fini(&e);
    throw std::runtime_error("fmu file " + path + " is not a zip archive (" + why + ")");
  }
  return Zip(z);
}

std::string read_entry(zip_t* z, zip_uint64_t index, const std::string& path,
                       const std::string& name) {
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(z, index, 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE))
    throw std::runtime_error("fmu file " + path + ": cannot read entry " + name);
  std::unique_ptr<zip_file_t, FileCloser> f(zip_fopen_index(z, index, 0));
  if (!f) throw std::runtime_error("fmu file " + path + ": cannot open entry " + name);
  std::string bytes(static_cast<std::size_t>(st.size), '\0');
  if (zip_fread(f.get(), bytes.data(), st.size) != static_cast<zip_int64_t>(st.size))
    throw std::runtime_error("fmu file " + path + ": entry " + name + " is truncated");
  return bytes;
}

}  // namespace

std::string read_archive_entry(const std::string& fmu_path, const std::string& entry) {
  Zip z = open_zip(fmu_path);
  const zip_int64_t index = zip_name_locate(z.get(), entry.c_str(), 0);
  if (index < 0) throw std::runtime_error("fmu file " + fmu_path + " has no " + entry);
  return read_entry(z.get(), static_cast<zip_uint64_t>(index), fmu_path, entry);
}

UnpackedArchive::UnpackedArchive(const std::string& fmu_path) {
  Zip z = open_zip(fmu_path);
  const char* tmp = std::getenv("TMPDIR");
  std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/cosim-fmu-XXXXXX";
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data()))
    throw std::runtime_error("fmu file " + fmu_path + ": cannot create a directory " + templ);
  dir_ = buf.data();
  try {
    const zip_int64_t n = zip_get_num_entries(z.get(), 0);
    for (zip_int64_t i = 0; i < n; ++i) {
      const auto index = static_cast<zip_uint64_t>(i);
      const std::string name = zip_get_name(z.get(), index, 0);
      const fs::path rel = fs::path(name).lexically_normal();
      if (rel.is_absolute() || rel.empty() || *rel.begin() == "..")
        throw std::runtime_error("fmu file " + fmu_path + ": entry " + name +
                                 " lies outside the archive");
      const fs::path out = fs::path(dir_) / rel;
      if (name.back() == '/') {
        fs::create_directories(out);
        continue;
      }
      fs::create_directories(out.parent_path());
      const std::string bytes = read_entry(z.get(), index, fmu_path, name);
      std::ofstream f(out, std::ios::binary);
      f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      if (!f) throw std::runtime_error("fmu file " + fmu_path + ": cannot write " + out.string());
    }
  } catch (...) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
    throw;
  }
}

UnpackedArchive::~UnpackedArchive() {
  std::error_code ec;  // a destructor does not throw; a leftover temp dir is harmless
  fs::remove_all(dir_, ec);
}

}  // namespace cosim::fmu
