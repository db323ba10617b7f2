#pragma once
// Where a backend's vendor XML comes from: options.config_file, else the vendor's environment
// variable (then the vendor reads it itself), else the deploy default copied next to the
// binaries, <dir of /proc/self/exe>/../deploy/dds/<file> (or beside the shared object holding
// the transport, for the `cosim` Python module in <build>/python).
#include <optional>
#include <string>

namespace cosim::detail {

// The deploy default for `file_name`, or nullopt if it does not exist.
std::optional<std::string> default_dds_config(const std::string& file_name);

// Whole file as a string; throws std::runtime_error naming the path.
std::string read_file(const std::string& path);

}  // namespace cosim::detail
