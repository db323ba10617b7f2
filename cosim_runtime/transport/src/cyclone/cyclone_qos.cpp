#include "cyclone/cyclone_qos.hpp"

namespace cosim::detail {

CycloneQos make_cyclone_qos(const TopicQos& in) {
  CycloneQos qos(dds_create_qos());
  dds_qos_t* q = qos.get();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, in.depth);
  if (in.transient_local) {
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
    // A late joiner gets what the durability service keeps, whose depth defaults to 1 in
    // Cyclone (not the writer's history depth): keep `depth`.
    dds_qset_durability_service(q, 0, DDS_HISTORY_KEEP_LAST, in.depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  }
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC,
                      in.lease.count() > 0 ? DDS_MSECS(in.lease.count()) : DDS_INFINITY);
  return qos;
}

}  // namespace cosim::detail
