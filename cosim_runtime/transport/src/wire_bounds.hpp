#pragma once
// Bound checks on write. Fast DDS does not enforce IDL bounds (its fixed_string truncates
// silently) and Cyclone readers silently drop oversized samples, so the binding refuses them
// up front, naming the type and field.
#include <cstddef>
#include <string>

namespace cosim::wire_bounds {

// Throws WireBoundError if bound != 0 and value is longer than bound.
void check_string(const char* type, const char* field, const std::string& value, std::size_t bound);

// Throws WireBoundError if size > bound.
void check_sequence(const char* type, const char* field, std::size_t size, std::size_t bound);

}  // namespace cosim::wire_bounds
