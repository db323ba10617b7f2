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

#define COSIM_CYC_PROTOCOL_TYPES(Plain, id) COSIM_CYC_TYPES(Plain, Plain)
#define COSIM_CYC_DATA_TYPES(Plain, id, idl, FIELDS, kind, shape) \
  COSIM_CYC_TYPES(Stamped<Plain>, Plain)
COSIM_PROTOCOL_TYPES(COSIM_CYC_PROTOCOL_TYPES)
COSIM_DATA_TYPES(COSIM_CYC_DATA_TYPES)
#undef COSIM_CYC_DATA_TYPES
#undef COSIM_CYC_PROTOCOL_TYPES
#undef COSIM_CYC_TYPES

}  // namespace cosim::cyclone_wire
