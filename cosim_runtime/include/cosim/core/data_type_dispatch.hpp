#pragma once
// Calls f(T{}) with the plain value type T of a data TypeId: the one place where generic code
// (the recorder) goes from a runtime type id to a compile-time type, for every type of the list
// (cosim/types/wire_types.hpp).
#include <stdexcept>
#include <string>

#include "cosim/transport/transport.hpp"

namespace cosim {

template <class F>
void with_data_type(TypeId t, F&& f) {
  switch (t) {
#define COSIM_DATA_CASE(Plain, id, idl, FIELDS, kind, shape) \
  case TypeId::id:                                           \
    f(Plain{});                                              \
    return;
    COSIM_DATA_TYPES(COSIM_DATA_CASE)
#undef COSIM_DATA_CASE
    default:
      break;
  }
  throw std::logic_error("type id " + std::to_string(static_cast<int>(t)) + " is not a data type");
}

}  // namespace cosim
