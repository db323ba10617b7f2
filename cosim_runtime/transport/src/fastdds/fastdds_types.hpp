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

#define COSIM_FAST_PROTOCOL_TYPES(Plain, id) COSIM_FAST_TYPES(Plain, Plain)
#define COSIM_FAST_DATA_TYPES(Plain, id, idl, FIELDS, kind, shape) \
  COSIM_FAST_TYPES(Stamped<Plain>, Plain)
COSIM_PROTOCOL_TYPES(COSIM_FAST_PROTOCOL_TYPES)
COSIM_DATA_TYPES(COSIM_FAST_DATA_TYPES)
#undef COSIM_FAST_DATA_TYPES
#undef COSIM_FAST_PROTOCOL_TYPES
#undef COSIM_FAST_TYPES

}  // namespace cosim::fastdds_wire
