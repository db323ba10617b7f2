#pragma once
// What the FMU unit tests share: the project's own FMU in the build tree, and an error's text.
#include <cstdlib>
#include <filesystem>
#include <string>

namespace cosim::fmu_testing {

// <build>/fmu/cmg_plant.fmu, found from $COSIM_BIN_DIR (ctest sets it) or the build's bin dir.
inline std::string project_fmu() {
  const char* bin = std::getenv("COSIM_BIN_DIR");
  return (std::filesystem::path(bin && *bin ? bin : COSIM_DEFAULT_BIN_DIR) / ".." / "fmu" /
          "cmg_plant.fmu")
      .lexically_normal()
      .string();
}

// What f() throws, or "(no error)".
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace cosim::fmu_testing
