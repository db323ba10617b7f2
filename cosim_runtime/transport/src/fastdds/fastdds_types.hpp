#pragma once
// Plain type -> Fast DDS generated type and its TopicDataType.
#include "cosim/transport/transport.hpp"
#include "fastdds/channelPubSubTypes.h"
#include "fastdds/cmgPubSubTypes.h"
#include "fastdds/cosim_protocolPubSubTypes.h"
#include "fastdds/pingPubSubTypes.h"
#include "fastdds/tendonPubSubTypes.h"

namespace cosim::fastdds_wire {

template <class Plain>
struct FastTypes;

#define COSIM_FAST_TYPES(PlainT, WireName)     \
  template <>                                  \
  struct FastTypes<PlainT> {                   \
    using Wire = wire::WireName;               \
    using PubSub = wire::WireName##PubSubType; \
  };

COSIM_FAST_TYPES(RunConfig, RunConfig)
COSIM_FAST_TYPES(Announcement, Announcement)
COSIM_FAST_TYPES(StepGrant, StepGrant)
COSIM_FAST_TYPES(StepDone, StepDone)
COSIM_FAST_TYPES(ParticipantEvent, ParticipantEvent)
COSIM_FAST_TYPES(Roster, Roster)
COSIM_FAST_TYPES(Shutdown, Shutdown)
COSIM_FAST_TYPES(SwapRequest, SwapRequest)
COSIM_FAST_TYPES(SwapReply, SwapReply)
COSIM_FAST_TYPES(Ping, Ping)
COSIM_FAST_TYPES(Stamped<CmgState>, CmgState)
COSIM_FAST_TYPES(Stamped<CmgMeasurement>, CmgMeasurement)
COSIM_FAST_TYPES(Stamped<CmgCommand>, CmgCommand)
COSIM_FAST_TYPES(Stamped<CmgDisturbance>, CmgDisturbance)
COSIM_FAST_TYPES(Stamped<CmgSaturationFlags>, CmgSaturationFlags)
COSIM_FAST_TYPES(Stamped<TendonArmState>, TendonArmState)
COSIM_FAST_TYPES(Stamped<TendonArmCommand>, TendonArmCommand)
COSIM_FAST_TYPES(Stamped<TendonArmOutputs>, TendonArmOutputs)
COSIM_FAST_TYPES(Stamped<ChannelDraw>, ChannelDraw)
COSIM_FAST_TYPES(Stamped<TendonTarget>, TendonTarget)
COSIM_FAST_TYPES(Stamped<TendonPlan>, TendonPlan)

#undef COSIM_FAST_TYPES

}  // namespace cosim::fastdds_wire
