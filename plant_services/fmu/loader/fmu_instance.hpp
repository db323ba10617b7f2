#pragma once
// One co-simulation instance of an FMI 2.0 FMU: the archive unpacked into a private directory,
// binaries/linux64/<modelIdentifier>.so dlopened, the fmi2 functions looked up, and an instance
// created (fmi2Instantiate) — then driven by the caller through the standard's sequence:
// set parameters, setup_experiment, enter/exit initialization mode, do_step ... Destruction
// terminates (if initialized), frees the instance, dlcloses and removes the directory.
// No DDS here: the participant service (fmu_service.cpp) and the unit tests both use it.
// Every failure is a std::runtime_error of one line naming the FMU, the call, its status and
// the last message the FMU logged.
#include <memory>
#include <string>
#include <vector>

#include "fmi2_api.hpp"
#include "fmu_archive.hpp"
#include "model_description.hpp"

namespace cosim::fmu {

class FmuInstance {
 public:
  FmuInstance(const std::string& fmu_path, const std::string& instance_name);
  ~FmuInstance();
  FmuInstance(const FmuInstance&) = delete;
  FmuInstance& operator=(const FmuInstance&) = delete;

  const ModelDescription& description() const noexcept { return description_; }
  const std::string& path() const noexcept { return path_; }

  void set_real(const std::vector<fmi2ValueReference>& vrs, const std::vector<double>& values);
  std::vector<double> get_real(const std::vector<fmi2ValueReference>& vrs);
  void setup_experiment(double start_time);
  void enter_initialization_mode();
  void exit_initialization_mode();
  // One communication step [t, t + h]; an error status throws, naming t and the FMU's message.
  void do_step(double t, double h);

  // The value references of these Real variables (throws naming a missing one).
  std::vector<fmi2ValueReference> value_references(const std::vector<std::string>& names) const;

  // What the logger callback stores (public for the C callback).
  struct Log {
    std::string last_message;
  };

 private:
  struct Functions;
  void check(fmi2Status status, const std::string& call);

  std::string path_;
  ModelDescription description_;
  UnpackedArchive unpacked_;
  void* library_ = nullptr;
  std::unique_ptr<Functions> fn_;
  std::unique_ptr<Log> log_;
  fmi2CallbackFunctions callbacks_{};
  fmi2Component component_ = nullptr;
  bool initialized_ = false;
};

}  // namespace cosim::fmu
