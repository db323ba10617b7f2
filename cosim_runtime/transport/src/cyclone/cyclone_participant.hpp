#pragma once
// One Cyclone participant with its publisher and subscriber (PARTITION = the run) and the
// topics created so far. Shared by the transport and every writer/reader it made, so the
// entities may be destroyed in any order: the participant goes last.
#include <dds/dds.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "cosim/transport/transport.hpp"
#include "cyclone/cyclone_domain.hpp"

namespace cosim::detail {

class CycloneParticipant {
 public:
  explicit CycloneParticipant(const TransportOptions& options);
  ~CycloneParticipant();
  CycloneParticipant(const CycloneParticipant&) = delete;
  CycloneParticipant& operator=(const CycloneParticipant&) = delete;

  dds_entity_t publisher() const { return publisher_; }
  dds_entity_t subscriber() const { return subscriber_; }

  // The topic `name` of `type`; created once, then reused. Throws on a type clash.
  dds_entity_t topic(const std::string& name, const dds_topic_descriptor_t* type);

 private:
  std::shared_ptr<CycloneDomain> domain_;
  std::mutex mutex_;
  dds_entity_t participant_ = 0;
  dds_entity_t publisher_ = 0;
  dds_entity_t subscriber_ = 0;
  std::map<std::string, std::pair<dds_entity_t, const dds_topic_descriptor_t*>> topics_;
};

// Throws std::runtime_error "<what>: <Cyclone's reason>" if rc is an error code.
dds_entity_t cyclone_check(dds_entity_t rc, const std::string& what);

}  // namespace cosim::detail
