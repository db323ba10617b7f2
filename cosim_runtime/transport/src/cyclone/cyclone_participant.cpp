#include "cyclone/cyclone_participant.hpp"

#include <memory>
#include <stdexcept>
#include <utility>

namespace cosim::detail {

dds_entity_t cyclone_check(dds_entity_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error(what + ": " + dds_strretcode(rc));
  return rc;
}

namespace {

// The participant QoS properties of the DDS Security specification's builtin plugins
// (dds.sec.auth.*, dds.sec.access.*, dds.sec.crypto.*), with Cyclone's own names of the plugin
// libraries it ships
// (libddsc0debian/libdds_security_{auth,ac,crypto}.so). Null without security.
std::unique_ptr<dds_qos_t, void (*)(dds_qos_t*)> security_qos(const SecurityFiles& f) {
  std::unique_ptr<dds_qos_t, void (*)(dds_qos_t*)> q(nullptr, dds_delete_qos);
  if (!f.enabled()) return q;
  q.reset(dds_create_qos());
  const auto file = [](const std::string& path) { return "file:" + path; };
  const std::pair<const char*, std::string> props[] = {
      {"dds.sec.auth.library.path", "dds_security_auth"},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.auth.identity_ca", file(f.identity_ca)},
      {"dds.sec.auth.identity_certificate", file(f.identity_certificate)},
      {"dds.sec.auth.private_key", file(f.private_key)},
      {"dds.sec.access.library.path", "dds_security_ac"},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.access.permissions_ca", file(f.permissions_ca)},
      {"dds.sec.access.governance", file(f.governance)},
      {"dds.sec.access.permissions", file(f.permissions)},
      {"dds.sec.crypto.library.path", "dds_security_crypto"},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"}};
  for (const auto& [name, value] : props) dds_qset_prop(q.get(), name, value.c_str());
  return q;
}

}  // namespace

CycloneParticipant::CycloneParticipant(const TransportOptions& options)
    : domain_(CycloneDomain::acquire(options.domain, options.config_file)) {
  participant_ = cyclone_check(
      dds_create_participant(options.domain, security_qos(options.security).get(), nullptr),
      "create_participant");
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
