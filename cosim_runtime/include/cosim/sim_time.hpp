#pragma once
// Simulated time is an integer count of nanoseconds; step k starts at t_k = k * h.
// There is deliberately no floating-point clock anywhere in the runtime (cf. HELICS helicsTime,
// libcosim time.hpp). Doubles appear only when a model needs seconds for its arithmetic.
#include <cstdint>

namespace cosim {

using StepIndex = std::int64_t;
using SimTimeNs = std::int64_t;

inline constexpr SimTimeNs kNsPerSecond = 1'000'000'000;

constexpr SimTimeNs step_start(StepIndex k, SimTimeNs step_ns) { return k * step_ns; }

// Seconds as a double, for models only (the report's equations are in seconds).
constexpr double to_seconds(SimTimeNs t) { return static_cast<double>(t) / 1e9; }

}  // namespace cosim
