#pragma once
// The part of the FMI 2.0 C API that the loader calls and the project's FMU implements: written
// from the FMI 2.0.x standard, section 2.1 (fmi2TypesPlatform.h, fmi2FunctionTypes.h,
// fmi2Functions.h), by hand and only as far as needed, since Debian packages no FMI headers.
// Plain C types and linkage: an FMU's shared library exports these names unprefixed
// (FMI2_FUNCTION_PREFIX unset), and both sides must agree on every layout here.
#include <cstddef>

extern "C" {

// Section 2.1.2, fmi2TypesPlatform.h ("default" platform).
using fmi2Component = void*;
using fmi2ComponentEnvironment = void*;
using fmi2ValueReference = unsigned int;
using fmi2Real = double;
using fmi2Integer = int;
using fmi2Boolean = int;
using fmi2Char = char;
using fmi2String = const fmi2Char*;
constexpr fmi2Boolean fmi2True = 1;
constexpr fmi2Boolean fmi2False = 0;

// Section 2.1.3: status returned by every function.
enum fmi2Status { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending };
// Section 2.1.5: the kind of instance fmi2Instantiate creates.
enum fmi2Type { fmi2ModelExchange, fmi2CoSimulation };

// Section 2.1.5: the callbacks the environment gives fmi2Instantiate.
using fmi2CallbackLogger = void (*)(fmi2ComponentEnvironment, fmi2String instance_name,
                                    fmi2Status status, fmi2String category, fmi2String message,
                                    ...);
using fmi2CallbackAllocateMemory = void* (*)(std::size_t count, std::size_t size);
using fmi2CallbackFreeMemory = void (*)(void* object);
using fmi2StepFinished = void (*)(fmi2ComponentEnvironment, fmi2Status status);
struct fmi2CallbackFunctions {
  fmi2CallbackLogger logger;
  fmi2CallbackAllocateMemory allocateMemory;
  fmi2CallbackFreeMemory freeMemory;
  fmi2StepFinished stepFinished;
  fmi2ComponentEnvironment componentEnvironment;
};

// Sections 2.1.4-2.1.7 and 4.2: the functions' types (the loader dlsyms them by these names).
using fmi2GetVersionTYPE = const char* (*)();
using fmi2InstantiateTYPE = fmi2Component (*)(fmi2String instance_name, fmi2Type fmu_type,
                                              fmi2String guid, fmi2String resource_location,
                                              const fmi2CallbackFunctions* functions,
                                              fmi2Boolean visible, fmi2Boolean logging_on);
using fmi2FreeInstanceTYPE = void (*)(fmi2Component);
using fmi2SetupExperimentTYPE = fmi2Status (*)(fmi2Component, fmi2Boolean tolerance_defined,
                                               fmi2Real tolerance, fmi2Real start_time,
                                               fmi2Boolean stop_time_defined, fmi2Real stop_time);
using fmi2EnterInitializationModeTYPE = fmi2Status (*)(fmi2Component);
using fmi2ExitInitializationModeTYPE = fmi2Status (*)(fmi2Component);
using fmi2TerminateTYPE = fmi2Status (*)(fmi2Component);
using fmi2GetRealTYPE = fmi2Status (*)(fmi2Component, const fmi2ValueReference vr[],
                                       std::size_t nvr, fmi2Real value[]);
using fmi2SetRealTYPE = fmi2Status (*)(fmi2Component, const fmi2ValueReference vr[],
                                       std::size_t nvr, const fmi2Real value[]);
using fmi2DoStepTYPE = fmi2Status (*)(fmi2Component, fmi2Real current_communication_point,
                                      fmi2Real communication_step_size,
                                      fmi2Boolean no_set_fmu_state_prior_to_current_point);

}  // extern "C"
