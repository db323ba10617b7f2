#include "config_path.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace cosim::detail {

namespace {

// <binary's directory>/../deploy/dds/<file>, if it exists.
std::optional<std::string> deployed_beside(const std::filesystem::path& binary,
                                           const std::string& file_name) {
  std::error_code ec;
  const auto path = binary.parent_path().parent_path() / "deploy" / "dds" / file_name;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  return path.string();
}

}  // namespace

std::optional<std::string> default_dds_config(const std::string& file_name) {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec)
    if (auto found = deployed_beside(exe, file_name)) return found;
  // A python participant's process is the interpreter (/usr/bin/python3): the files are then
  // beside the shared object that holds this code, the `cosim` module (<build>/python/).
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&default_dds_config), &info) != 0 && info.dli_fname &&
      *info.dli_fname)
    return deployed_beside(std::filesystem::absolute(info.dli_fname, ec), file_name);
  return std::nullopt;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read DDS config file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace cosim::detail
