#pragma once
// A NaN or infinite value must stop the run with a message naming the field, not poison a
// model's state: every service checks what it receives with this one helper.
#include <cmath>
#include <stdexcept>
#include <string>

#include "cosim/core/record_fields.hpp"
#include "cosim/sim_time.hpp"

namespace cosim {

// Throws std::domain_error "WHAT of step K has FIELD = VALUE" for the first non-finite field.
template <class T>
void require_finite(const T& value, const std::string& what, StepIndex step) {
  const auto values = RecordFields<T>::values(value);
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw std::domain_error(what + " of step " + std::to_string(step) + " has " +
                              RecordFields<T>::names()[i] + " = " + std::to_string(values[i]));
}

}  // namespace cosim
