#include "fmu_instance.hpp"

#include <dlfcn.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace cosim::fmu {

struct FmuInstance::Functions {
  fmi2InstantiateTYPE instantiate = nullptr;
  fmi2FreeInstanceTYPE free_instance = nullptr;
  fmi2SetupExperimentTYPE setup_experiment = nullptr;
  fmi2EnterInitializationModeTYPE enter_initialization_mode = nullptr;
  fmi2ExitInitializationModeTYPE exit_initialization_mode = nullptr;
  fmi2TerminateTYPE terminate = nullptr;
  fmi2GetRealTYPE get_real = nullptr;
  fmi2SetRealTYPE set_real = nullptr;
  fmi2DoStepTYPE do_step = nullptr;
};

namespace {

const char* status_name(fmi2Status s) {
  switch (s) {
    case fmi2OK:
      return "fmi2OK";
    case fmi2Warning:
      return "fmi2Warning";
    case fmi2Discard:
      return "fmi2Discard";
    case fmi2Error:
      return "fmi2Error";
    case fmi2Fatal:
      return "fmi2Fatal";
    case fmi2Pending:
      return "fmi2Pending";
  }
  return "an unknown status";
}

// The FMU's messages: kept (the last one goes into an error), and printed on stderr when they
// are warnings or errors (the participant's log), as the standard leaves their use to us.
extern "C" void fmu_logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                           fmi2String category, fmi2String message, ...) {
  char buf[1024];
  va_list args;
  va_start(args, message);
  std::vsnprintf(buf, sizeof buf, message ? message : "", args);
  va_end(args);
  if (env) static_cast<FmuInstance::Log*>(env)->last_message = buf;
  if (status != fmi2OK)
    std::fprintf(stderr, "fmu %s [%s, %s]: %s\n", instance ? instance : "?", status_name(status),
                 category ? category : "", buf);
}

template <class F>
F lookup(void* library, const char* name, const std::string& so) {
  void* p = dlsym(library, name);
  if (!p) throw std::runtime_error("fmu library " + so + " does not export " + name);
  return reinterpret_cast<F>(p);
}

}  // namespace

FmuInstance::FmuInstance(const std::string& fmu_path, const std::string& instance_name)
    : path_(fmu_path),
      description_(read_model_description(fmu_path)),
      unpacked_(fmu_path),
      fn_(std::make_unique<Functions>()),
      log_(std::make_unique<Log>()) {
  namespace fs = std::filesystem;
  const std::string so =
      (fs::path(unpacked_.dir()) / "binaries" / "linux64" / (description_.model_identifier + ".so"))
          .string();
  if (!fs::exists(so))
    throw std::runtime_error("fmu file " + fmu_path + " has no binaries/linux64/" +
                             description_.model_identifier + ".so (only linux64 is supported)");
  // RTLD_LOCAL: two FMUs (or an FMU and the host) may export the same fmi2 names.
  library_ = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library_) throw std::runtime_error("fmu file " + fmu_path + ": dlopen failed: " + dlerror());
  const std::string name = "binaries/linux64/" + description_.model_identifier + ".so";
  try {
    fn_->instantiate = lookup<fmi2InstantiateTYPE>(library_, "fmi2Instantiate", name);
    fn_->free_instance = lookup<fmi2FreeInstanceTYPE>(library_, "fmi2FreeInstance", name);
    fn_->setup_experiment = lookup<fmi2SetupExperimentTYPE>(library_, "fmi2SetupExperiment", name);
    fn_->enter_initialization_mode =
        lookup<fmi2EnterInitializationModeTYPE>(library_, "fmi2EnterInitializationMode", name);
    fn_->exit_initialization_mode =
        lookup<fmi2ExitInitializationModeTYPE>(library_, "fmi2ExitInitializationMode", name);
    fn_->terminate = lookup<fmi2TerminateTYPE>(library_, "fmi2Terminate", name);
    fn_->get_real = lookup<fmi2GetRealTYPE>(library_, "fmi2GetReal", name);
    fn_->set_real = lookup<fmi2SetRealTYPE>(library_, "fmi2SetReal", name);
    fn_->do_step = lookup<fmi2DoStepTYPE>(library_, "fmi2DoStep", name);
    callbacks_ = {fmu_logger, std::calloc, std::free, nullptr, log_.get()};
    const std::string resources = "file://" + (fs::path(unpacked_.dir()) / "resources").string();
    component_ =
        fn_->instantiate(instance_name.c_str(), fmi2CoSimulation, description_.guid.c_str(),
                         resources.c_str(), &callbacks_, fmi2False, fmi2False);
    if (!component_)
      throw std::runtime_error("fmu file " + fmu_path + ": fmi2Instantiate failed" +
                               (log_->last_message.empty() ? "" : ": " + log_->last_message));
  } catch (...) {
    dlclose(library_);
    throw;
  }
}

FmuInstance::~FmuInstance() {
  if (initialized_) fn_->terminate(component_);
  fn_->free_instance(component_);
  dlclose(library_);
}

void FmuInstance::check(fmi2Status status, const std::string& call) {
  if (status == fmi2OK || status == fmi2Warning) return;
  throw std::runtime_error("fmu " + path_ + ": " + call + " returned " + status_name(status) +
                           (log_->last_message.empty() ? "" : ": " + log_->last_message));
}

void FmuInstance::set_real(const std::vector<fmi2ValueReference>& vrs,
                           const std::vector<double>& values) {
  if (vrs.size() != values.size()) throw std::logic_error("set_real: sizes differ");
  check(fn_->set_real(component_, vrs.data(), vrs.size(), values.data()), "fmi2SetReal");
}

std::vector<double> FmuInstance::get_real(const std::vector<fmi2ValueReference>& vrs) {
  std::vector<double> values(vrs.size());
  check(fn_->get_real(component_, vrs.data(), vrs.size(), values.data()), "fmi2GetReal");
  return values;
}

void FmuInstance::setup_experiment(double start_time) {
  check(fn_->setup_experiment(component_, fmi2False, 0.0, start_time, fmi2False, 0.0),
        "fmi2SetupExperiment");
}

void FmuInstance::enter_initialization_mode() {
  check(fn_->enter_initialization_mode(component_), "fmi2EnterInitializationMode");
}

void FmuInstance::exit_initialization_mode() {
  check(fn_->exit_initialization_mode(component_), "fmi2ExitInitializationMode");
  initialized_ = true;
}

void FmuInstance::do_step(double t, double h) {
  char when[64];
  std::snprintf(when, sizeof when, "fmi2DoStep(t = %.9g s, h = %.9g s)", t, h);
  check(fn_->do_step(component_, t, h, fmi2True), when);
}

std::vector<fmi2ValueReference> FmuInstance::value_references(
    const std::vector<std::string>& names) const {
  std::vector<fmi2ValueReference> out;
  for (const auto& n : names)
    out.push_back(description_.real(n, "fmu file " + path_).value_reference);
  return out;
}

}  // namespace cosim::fmu
