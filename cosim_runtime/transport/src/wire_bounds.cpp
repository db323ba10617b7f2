#include "wire_bounds.hpp"

#include "cosim/transport/transport.hpp"

namespace cosim::wire_bounds {

void check_string(const char* type, const char* field, const std::string& value,
                  std::size_t bound) {
  if (bound != 0 && value.size() > bound) {
    throw WireBoundError(std::string(type) + "." + field + ": " + std::to_string(value.size()) +
                         " characters exceed the IDL bound of " + std::to_string(bound));
  }
}

void check_sequence(const char* type, const char* field, std::size_t size, std::size_t bound) {
  if (size > bound) {
    throw WireBoundError(std::string(type) + "." + field + ": " + std::to_string(size) +
                         " elements exceed the IDL bound of " + std::to_string(bound));
  }
}

}  // namespace cosim::wire_bounds
