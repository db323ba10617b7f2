#pragma once
// Plain type -> Cyclone generated C type and its topic descriptor.
#include "cosim/transport/transport.hpp"
#include "cyclone/channel.h"
#include "cyclone/cmg.h"
#include "cyclone/cosim_protocol.h"
#include "cyclone/ping.h"
#include "cyclone/tendon.h"

namespace cosim::cyclone_wire {

template <class Plain>
struct CycloneTypes;

#define COSIM_CYC_TYPES(PlainT, WireName)                                                       \
  template <>                                                                                   \
  struct CycloneTypes<PlainT> {                                                                 \
    using Wire = cosim_wire_##WireName;                                                         \
    static const dds_topic_descriptor_t* descriptor() { return &cosim_wire_##WireName##_desc; } \
  };

COSIM_CYC_TYPES(RunConfig, RunConfig)
COSIM_CYC_TYPES(Announcement, Announcement)
COSIM_CYC_TYPES(StepGrant, StepGrant)
COSIM_CYC_TYPES(StepDone, StepDone)
COSIM_CYC_TYPES(ParticipantEvent, ParticipantEvent)
COSIM_CYC_TYPES(Roster, Roster)
COSIM_CYC_TYPES(Shutdown, Shutdown)
COSIM_CYC_TYPES(SwapRequest, SwapRequest)
COSIM_CYC_TYPES(SwapReply, SwapReply)
COSIM_CYC_TYPES(Ping, Ping)
COSIM_CYC_TYPES(Stamped<CmgState>, CmgState)
COSIM_CYC_TYPES(Stamped<CmgMeasurement>, CmgMeasurement)
COSIM_CYC_TYPES(Stamped<CmgCommand>, CmgCommand)
COSIM_CYC_TYPES(Stamped<CmgDisturbance>, CmgDisturbance)
COSIM_CYC_TYPES(Stamped<CmgSaturationFlags>, CmgSaturationFlags)
COSIM_CYC_TYPES(Stamped<TendonArmState>, TendonArmState)
COSIM_CYC_TYPES(Stamped<TendonArmCommand>, TendonArmCommand)
COSIM_CYC_TYPES(Stamped<TendonArmOutputs>, TendonArmOutputs)
COSIM_CYC_TYPES(Stamped<ChannelDraw>, ChannelDraw)
COSIM_CYC_TYPES(Stamped<TendonTarget>, TendonTarget)
COSIM_CYC_TYPES(Stamped<TendonPlan>, TendonPlan)

#undef COSIM_CYC_TYPES

}  // namespace cosim::cyclone_wire
