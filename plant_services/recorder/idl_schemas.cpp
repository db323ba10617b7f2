#include "idl_schemas.hpp"

#include <stdexcept>

#include "cosim/core/service_catalog.hpp"

namespace cosim::recording {
namespace {
#include "idl_texts.inc"
}  // namespace

IdlSchema idl_schema(TypeId type) {
  // The wire type's IDL name is "cosim::wire::" + the plain type's name (idl/*.idl).
  const std::string name = std::string("cosim::wire::") + type_name(type);
  switch (type) {
#define COSIM_IDL_CASE(Plain, id, idl, FIELDS, kind, shape) \
  case TypeId::id:                                          \
    return {name, k_##idl##_idl};
    COSIM_DATA_TYPES(COSIM_IDL_CASE)
#undef COSIM_IDL_CASE
    default:
      break;
  }
  throw std::logic_error("type id " + std::to_string(static_cast<int>(type)) +
                         " is not a data type");
}

}  // namespace cosim::recording
