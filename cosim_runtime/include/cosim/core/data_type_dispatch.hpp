#pragma once
// Calls f(T{}) with the plain value type T of a data TypeId: the one place where generic code
// (the recorder) goes from a runtime type id to a compile-time type.
#include <stdexcept>
#include <string>

#include "cosim/transport/transport.hpp"

namespace cosim {

template <class F>
void with_data_type(TypeId t, F&& f) {
  switch (t) {
    case TypeId::cmg_state:
      f(CmgState{});
      return;
    case TypeId::cmg_measurement:
      f(CmgMeasurement{});
      return;
    case TypeId::cmg_command:
      f(CmgCommand{});
      return;
    case TypeId::cmg_disturbance:
      f(CmgDisturbance{});
      return;
    case TypeId::cmg_saturation:
      f(CmgSaturationFlags{});
      return;
    case TypeId::tendon_state:
      f(TendonArmState{});
      return;
    case TypeId::tendon_command:
      f(TendonArmCommand{});
      return;
    case TypeId::tendon_outputs:
      f(TendonArmOutputs{});
      return;
    case TypeId::channel_draw:
      f(ChannelDraw{});
      return;
    case TypeId::tendon_target:
      f(TendonTarget{});
      return;
    case TypeId::tendon_plan:
      f(TendonPlan{});
      return;
    default:
      break;
  }
  throw std::logic_error("type id " + std::to_string(static_cast<int>(t)) + " is not a data type");
}

}  // namespace cosim
