#pragma once
// TopicQos -> Fast DDS writer/reader QoS (RELIABLE, KEEP_LAST depth, durability, liveliness).
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "cosim/transport/transport.hpp"

namespace cosim::detail {

void apply(const TopicQos& in, eprosima::fastdds::dds::DataWriterQos& out);
void apply(const TopicQos& in, eprosima::fastdds::dds::DataReaderQos& out);

}  // namespace cosim::detail
