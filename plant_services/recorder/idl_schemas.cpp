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
    case TypeId::cmg_state:
    case TypeId::cmg_measurement:
    case TypeId::cmg_command:
    case TypeId::cmg_disturbance:
    case TypeId::cmg_saturation:
      return {name, k_cmg_idl};
    case TypeId::tendon_state:
    case TypeId::tendon_command:
    case TypeId::tendon_outputs:
    case TypeId::tendon_target:
    case TypeId::tendon_plan:
      return {name, k_tendon_idl};
    case TypeId::channel_draw:
      return {name, k_channel_idl};
    default:
      break;
  }
  throw std::logic_error("type id " + std::to_string(static_cast<int>(type)) +
                         " is not a data type");
}

}  // namespace cosim::recording
