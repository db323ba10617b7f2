#pragma once
// Maps a runtime TypeId to its plain C++ type, so each backend writes its reader and writer once
// as templates and instantiates them for every wire type from a single switch.
#include <stdexcept>
#include <type_traits>

#include "cosim/transport/transport.hpp"

namespace cosim::detail {

// Calls f(std::type_identity<Plain>{}) for the plain type of `id` and returns its result.
template <class F>
decltype(auto) visit_type(TypeId id, F&& f) {
  switch (id) {
#define COSIM_PROTOCOL_CASE(Plain, id) \
  case TypeId::id:                     \
    return f(std::type_identity<Plain>{});
#define COSIM_DATA_CASE(Plain, id, idl, FIELDS, kind, shape) \
  case TypeId::id:                                           \
    return f(std::type_identity<Stamped<Plain>>{});
    COSIM_PROTOCOL_TYPES(COSIM_PROTOCOL_CASE)
    COSIM_DATA_TYPES(COSIM_DATA_CASE)
#undef COSIM_DATA_CASE
#undef COSIM_PROTOCOL_CASE
  }
  throw std::invalid_argument("unknown cosim::TypeId " + std::to_string(static_cast<int>(id)));
}

}  // namespace cosim::detail
