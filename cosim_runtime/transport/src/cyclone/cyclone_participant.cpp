#include "cyclone/cyclone_participant.hpp"

#include <stdexcept>

namespace cosim::detail {

dds_entity_t cyclone_check(dds_entity_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error(what + ": " + dds_strretcode(rc));
  return rc;
}

CycloneParticipant::CycloneParticipant(const TransportOptions& options)
    : domain_(CycloneDomain::acquire(options.domain, options.config_file)) {
  participant_ =
      cyclone_check(dds_create_participant(options.domain, nullptr, nullptr), "create_participant");
  dds_qos_t* qos = dds_create_qos();
  if (!options.partition.empty()) dds_qset_partition1(qos, options.partition.c_str());
  publisher_ = dds_create_publisher(participant_, qos, nullptr);
  subscriber_ = dds_create_subscriber(participant_, qos, nullptr);
  dds_delete_qos(qos);
  if (publisher_ < 0 || subscriber_ < 0) {
    const dds_entity_t rc = publisher_ < 0 ? publisher_ : subscriber_;
    dds_delete(participant_);
    cyclone_check(rc, "create_publisher/create_subscriber");
  }
}

CycloneParticipant::~CycloneParticipant() { dds_delete(participant_); }

dds_entity_t CycloneParticipant::topic(const std::string& name,
                                       const dds_topic_descriptor_t* type) {
  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) {
    if (it->second.second != type) {
      throw std::invalid_argument("topic '" + name + "' already exists with type " +
                                  it->second.second->m_typename);
    }
    return it->second.first;
  }
  const dds_entity_t t =
      cyclone_check(dds_create_topic(participant_, type, name.c_str(), nullptr, nullptr),
                    "create_topic '" + name + "'");
  topics_.emplace(name, std::make_pair(t, type));
  return t;
}

}  // namespace cosim::detail
