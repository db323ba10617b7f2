// The CMG plant as an FMI 2.0 co-simulation FMU: the fmi2 C API over the project's own model
// code (make_cmg_model, CmgActuatorLimits, CmgPlantStepper), so that one doStep(t, h) does
// exactly what cmg_plant's update does over one segment [t, t + h] of a step: limit the held
// command from the state at t (when `limits` is 1), then integrate with CVODE. The state outputs
// are x at the current communication point; no input reaches an output without a doStep (no
// direct feedthrough), which is cmg_plant's timing (state of step k = x(t_k)).
//
// Exports the functions of FMI 2.0 sections 2.1 and 4.2 that a co-simulation master needs for
// Real variables; the Integer/Boolean/String accessors accept only empty lists, and FMU state
// get/set, directional derivatives and asynchronous doStep are not supported (fmi2Error).
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "cmg_actuator_limits.hpp"
#include "cmg_model_factory.hpp"
#include "cmg_plant_fmu_variables.hpp"
#include "cmg_plant_stepper.hpp"
#include "cmg_state_vector.hpp"
#include "fmi2_api.hpp"

#define COSIM_FMI2_EXPORT extern "C" __attribute__((visibility("default")))

namespace {

using namespace cosim::cmg_fmu;

struct Instance {
  Instance(std::string instance_name, const fmi2CallbackFunctions& functions)
      : name(std::move(instance_name)), callbacks(functions) {
    for (unsigned i = 0; i < kVariableCount; ++i) values[i] = kVariables[i].start;
  }

  std::string name;
  fmi2CallbackFunctions callbacks;
  std::array<double, kVariableCount> values{};
  bool initialized = false;
  std::optional<cosim::CmgPlantStepper> stepper;
  cosim::CmgActuatorLimits limits{};
  cosim::CmgState x{};
};

Instance* as_instance(fmi2Component c) { return static_cast<Instance*>(c); }

void log(const Instance& in, fmi2Status status, const char* category, const std::string& msg) {
  if (in.callbacks.logger)
    in.callbacks.logger(in.callbacks.componentEnvironment, in.name.c_str(), status, category, "%s",
                        msg.c_str());
}

// Before initialization the state outputs show the initial-state parameters.
void publish_state(Instance& in, const cosim::CmgState& x) {
  const cosim::CmgStateVector v = cosim::to_vector(x);
  for (unsigned i = 0; i < cosim::kCmgStateSize; ++i) in.values[kState + i] = v[i];
}

cosim::CmgState initial_state(const Instance& in) {
  cosim::CmgStateVector v{};
  for (unsigned i = 0; i < cosim::kCmgStateSize; ++i) v[i] = in.values[kInitial + i];
  return cosim::to_cmg_state(v);
}

fmi2Status guarded(fmi2Component c, const char* what, auto&& f) {
  if (!c) return fmi2Error;
  Instance& in = *as_instance(c);
  try {
    return f(in);
  } catch (const std::exception& e) {
    log(in, fmi2Error, "error", std::string(what) + ": " + e.what());
    return fmi2Error;
  }
}

fmi2Status empty_only(fmi2Component c, std::size_t nvr, const char* what) {
  if (nvr == 0) return fmi2OK;
  if (c)
    log(*as_instance(c), fmi2Error, "error", std::string(what) + ": the FMU has no such variables");
  return fmi2Error;
}

}  // namespace

COSIM_FMI2_EXPORT const char* fmi2GetTypesPlatform() { return "default"; }
COSIM_FMI2_EXPORT const char* fmi2GetVersion() { return "2.0"; }

COSIM_FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String instance_name, fmi2Type fmu_type,
                                                fmi2String guid, fmi2String /*resources*/,
                                                const fmi2CallbackFunctions* functions,
                                                fmi2Boolean /*visible*/,
                                                fmi2Boolean /*logging_on*/) {
  auto fail = [&](const char* msg) -> fmi2Component {
    if (functions && functions->logger)
      functions->logger(functions->componentEnvironment, instance_name ? instance_name : "",
                        fmi2Error, "error", "%s", msg);
    return nullptr;
  };
  if (!functions) return nullptr;
  if (fmu_type != fmi2CoSimulation) return fail("cmg_plant is a co-simulation FMU only");
  if (!guid || kGuid != guid) return fail("guid does not match the modelDescription.xml's");
  auto* in = new (std::nothrow) Instance(instance_name ? instance_name : "", *functions);
  if (!in) return fail("out of memory");
  return in;
}

COSIM_FMI2_EXPORT void fmi2FreeInstance(fmi2Component c) { delete as_instance(c); }

COSIM_FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean, std::size_t,
                                                 const fmi2String[]) {
  return c ? fmi2OK : fmi2Error;
}

COSIM_FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real,
                                                 fmi2Boolean, fmi2Real) {
  return c ? fmi2OK : fmi2Error;
}

COSIM_FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return c ? fmi2OK : fmi2Error;
}

// The parameters are final here: the model, the CVODE tolerances and x(0) (cmg_plant reads the
// same from its settings at start).
COSIM_FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2ExitInitializationMode", [](Instance& in) {
    const double m = in.values[kModel];
    if (m != 0 && m != 1 && m != 2) {
      log(in, fmi2Error, "error", "model must be 0, 1 or 2, got " + std::to_string(m));
      return fmi2Error;
    }
    cosim::CvodeSettings cv;
    cv.rtol = in.values[kRtol];
    cv.atol = in.values[kAtol];
    if (!(cv.rtol > 0) || !(cv.atol > 0)) {
      log(in, fmi2Error, "error", "cvode.rtol and cvode.atol must be > 0");
      return fmi2Error;
    }
    const std::string model(cosim::kCmgModelNames[static_cast<std::size_t>(m)]);
    in.stepper.emplace(cosim::make_cmg_model(model, cosim::CmgParameters{}), cv);
    in.x = initial_state(in);
    publish_state(in, in.x);
    in.initialized = true;
    return fmi2OK;
  });
}

COSIM_FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c) { return c ? fmi2OK : fmi2Error; }
COSIM_FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, "fmi2Reset", [](Instance& in) {
    in.initialized = false;
    in.stepper.reset();
    for (unsigned i = 0; i < kVariableCount; ++i) in.values[i] = kVariables[i].start;
    return fmi2OK;
  });
}

COSIM_FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[],
                                         std::size_t nvr, fmi2Real value[]) {
  return guarded(c, "fmi2GetReal", [&](Instance& in) {
    if (!in.initialized) publish_state(in, initial_state(in));
    for (std::size_t i = 0; i < nvr; ++i) {
      if (vr[i] >= kVariableCount) {
        log(in, fmi2Error, "error", "no variable with valueReference " + std::to_string(vr[i]));
        return fmi2Error;
      }
      value[i] = in.values[vr[i]];
    }
    return fmi2OK;
  });
}

// Inputs at any time; parameters only before initialization ends (variability fixed).
COSIM_FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[],
                                         std::size_t nvr, const fmi2Real value[]) {
  return guarded(c, "fmi2SetReal", [&](Instance& in) {
    for (std::size_t i = 0; i < nvr; ++i) {
      const bool known = vr[i] < kVariableCount;
      const Causality k = known ? kVariables[vr[i]].causality : Causality::output;
      if (!known || k == Causality::output || (k == Causality::parameter && in.initialized)) {
        log(in, fmi2Error, "error",
            "valueReference " + std::to_string(vr[i]) + " cannot be set now");
        return fmi2Error;
      }
      in.values[vr[i]] = value[i];
    }
    return fmi2OK;
  });
}

COSIM_FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference[],
                                            std::size_t nvr, fmi2Integer[]) {
  return empty_only(c, nvr, "fmi2GetInteger");
}
COSIM_FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference[],
                                            std::size_t nvr, const fmi2Integer[]) {
  return empty_only(c, nvr, "fmi2SetInteger");
}
COSIM_FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference[],
                                            std::size_t nvr, fmi2Boolean[]) {
  return empty_only(c, nvr, "fmi2GetBoolean");
}
COSIM_FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference[],
                                            std::size_t nvr, const fmi2Boolean[]) {
  return empty_only(c, nvr, "fmi2SetBoolean");
}
COSIM_FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[],
                                           std::size_t nvr, fmi2String[]) {
  return empty_only(c, nvr, "fmi2GetString");
}
COSIM_FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[],
                                           std::size_t nvr, const fmi2String[]) {
  return empty_only(c, nvr, "fmi2SetString");
}

// One segment of cmg_plant's update: u held over [t, t + h], limited from x(t) over h.
COSIM_FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h,
                                        fmi2Boolean /*no_set_fmu_state_prior*/) {
  return guarded(c, "fmi2DoStep", [&](Instance& in) {
    if (!in.initialized) {
      log(in, fmi2Error, "error", "fmi2DoStep before fmi2ExitInitializationMode");
      return fmi2Error;
    }
    const cosim::CmgCommand u{in.values[kCommand], in.values[kCommand + 1],
                              in.values[kCommand + 2]};
    const cosim::CmgDisturbance d{in.values[kDisturbance], in.values[kDisturbance + 1],
                                  in.values[kDisturbance + 2]};
    cosim::CmgCommand applied = u;
    cosim::CmgSaturation sat;
    if (in.values[kLimits] != 0) {
      const auto limited = in.limits.apply(in.x, u, h);
      applied = limited.applied;
      sat = limited.saturation;
    }
    in.x = in.stepper->step(in.x, applied, d, t, h);
    publish_state(in, in.x);
    in.values[kSaturation] = sat.u1 ? 1.0 : 0.0;
    in.values[kSaturation + 1] = sat.u2 ? 1.0 : 0.0;
    in.values[kSaturation + 2] = sat.u3 ? 1.0 : 0.0;
    in.values[kSaturation + 3] = sat.theta3_dot ? 1.0 : 0.0;
    return fmi2OK;
  });
}

COSIM_FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component) { return fmi2Error; }

// The signatures above are the standard's (fmi2_api.hpp): a mismatch does not compile.
static_assert(std::is_same_v<decltype(&fmi2Instantiate), fmi2InstantiateTYPE>);
static_assert(std::is_same_v<decltype(&fmi2FreeInstance), fmi2FreeInstanceTYPE>);
static_assert(std::is_same_v<decltype(&fmi2SetupExperiment), fmi2SetupExperimentTYPE>);
static_assert(
    std::is_same_v<decltype(&fmi2EnterInitializationMode), fmi2EnterInitializationModeTYPE>);
static_assert(
    std::is_same_v<decltype(&fmi2ExitInitializationMode), fmi2ExitInitializationModeTYPE>);
static_assert(std::is_same_v<decltype(&fmi2Terminate), fmi2TerminateTYPE>);
static_assert(std::is_same_v<decltype(&fmi2GetReal), fmi2GetRealTYPE>);
static_assert(std::is_same_v<decltype(&fmi2SetReal), fmi2SetRealTYPE>);
static_assert(std::is_same_v<decltype(&fmi2DoStep), fmi2DoStepTYPE>);
