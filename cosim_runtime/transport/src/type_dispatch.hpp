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
    case TypeId::run_config:
      return f(std::type_identity<RunConfig>{});
    case TypeId::announcement:
      return f(std::type_identity<Announcement>{});
    case TypeId::step_grant:
      return f(std::type_identity<StepGrant>{});
    case TypeId::step_done:
      return f(std::type_identity<StepDone>{});
    case TypeId::participant_event:
      return f(std::type_identity<ParticipantEvent>{});
    case TypeId::roster:
      return f(std::type_identity<Roster>{});
    case TypeId::shutdown:
      return f(std::type_identity<Shutdown>{});
    case TypeId::swap_request:
      return f(std::type_identity<SwapRequest>{});
    case TypeId::swap_reply:
      return f(std::type_identity<SwapReply>{});
    case TypeId::ping:
      return f(std::type_identity<Ping>{});
    case TypeId::cmg_state:
      return f(std::type_identity<Stamped<CmgState>>{});
    case TypeId::cmg_measurement:
      return f(std::type_identity<Stamped<CmgMeasurement>>{});
    case TypeId::cmg_command:
      return f(std::type_identity<Stamped<CmgCommand>>{});
    case TypeId::cmg_disturbance:
      return f(std::type_identity<Stamped<CmgDisturbance>>{});
    case TypeId::cmg_saturation:
      return f(std::type_identity<Stamped<CmgSaturationFlags>>{});
    case TypeId::tendon_state:
      return f(std::type_identity<Stamped<TendonArmState>>{});
    case TypeId::tendon_command:
      return f(std::type_identity<Stamped<TendonArmCommand>>{});
    case TypeId::tendon_outputs:
      return f(std::type_identity<Stamped<TendonArmOutputs>>{});
    case TypeId::channel_draw:
      return f(std::type_identity<Stamped<ChannelDraw>>{});
    case TypeId::tendon_target:
      return f(std::type_identity<Stamped<TendonTarget>>{});
    case TypeId::tendon_plan:
      return f(std::type_identity<Stamped<TendonPlan>>{});
  }
  throw std::invalid_argument("unknown cosim::TypeId " + std::to_string(static_cast<int>(id)));
}

}  // namespace cosim::detail
