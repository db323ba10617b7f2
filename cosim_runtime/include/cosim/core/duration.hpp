#pragma once
#include <string>

#include "cosim/sim_time.hpp"

namespace cosim {

// Parses a duration such as "5ms", "30s", "1.5s", "250us", "100ns" or a bare integer count of
// nanoseconds into integer nanoseconds. Decimal values are converted exactly (no binary
// floating point is involved), so "0.005s" and "5ms" are the same 5'000'000 ns.
// Throws std::invalid_argument saying what was expected.
SimTimeNs parse_duration(const std::string& text);

// A duration a user writes (a scenario, --set): the same, but a bare number other than 0 is
// refused, since `step: 5` would silently be 5 ns where 5 ms or 5 s was meant.
SimTimeNs parse_user_duration(const std::string& text);

// Formats integer nanoseconds as exact decimal seconds ("0.005", "12", "1.000000001").
std::string format_seconds(SimTimeNs ns);

}  // namespace cosim
