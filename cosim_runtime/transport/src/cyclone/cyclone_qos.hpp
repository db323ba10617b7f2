#pragma once
// TopicQos -> Cyclone writer/reader QoS (RELIABLE, KEEP_LAST depth, durability, liveliness).
#include <dds/dds.h>

#include <memory>

#include "cosim/transport/transport.hpp"

namespace cosim::detail {

// A dds_qos_t owned by the caller via unique_ptr semantics.
struct CycloneQosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using CycloneQos = std::unique_ptr<dds_qos_t, CycloneQosDeleter>;

CycloneQos make_cyclone_qos(const TopicQos& in);

}  // namespace cosim::detail
