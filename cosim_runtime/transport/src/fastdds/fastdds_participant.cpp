#include "fastdds/fastdds_participant.hpp"

#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <stdexcept>
#include <utility>

#include "config_path.hpp"
#include "fastdds/thread_id_cache.hpp"

namespace cosim::detail {

namespace dds = eprosima::fastdds::dds;

namespace {

// Profile of deploy/dds/fastdds_profiles.xml; other files may use their default profile.
constexpr const char* kProfile = "cosim_participant";

const char* env(const char* name) {
  const char* v = std::getenv(name);
  return (v != nullptr && *v != '\0') ? v : nullptr;
}

// Loads the vendor XML (see config_path.hpp for the order) and returns the participant QoS.
dds::DomainParticipantQos participant_qos(const TransportOptions& options) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  std::string file = options.config_file;
  // Fast DDS 2.9 reads FASTRTPS_DEFAULT_PROFILES_FILE itself (load_profiles below); newer
  // releases renamed it FASTDDS_DEFAULT_PROFILES_FILE, which 2.9 ignores, so we honour it.
  if (file.empty() && env("FASTRTPS_DEFAULT_PROFILES_FILE") == nullptr) {
    if (const char* f = env("FASTDDS_DEFAULT_PROFILES_FILE")) {
      file = f;
    } else if (auto deployed = default_dds_config("fastdds_profiles.xml")) {
      file = *deployed;
    } else {
      std::fprintf(stderr,
                   "cosim transport (fast): no deploy/dds/fastdds_profiles.xml next to the "
                   "binaries; using Fast DDS defaults (cross-vendor discovery may be slow)\n");
    }
  }
  factory->load_profiles();
  if (!file.empty() && factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot load Fast DDS profiles '" + file + "'");
  }
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  if (factory->get_participant_qos_from_profile(kProfile, qos) != ReturnCode_t::RETCODE_OK) {
    qos = factory->get_default_participant_qos();
  }
  return qos;
}

// The DDS Security specification's builtin plugins under Fast DDS 2.9's property names
// (dds.sec.auth.plugin = builtin.PKI-DH, ...). Nothing without security.
void add_security(const SecurityFiles& f, dds::DomainParticipantQos& qos) {
  if (!f.enabled()) return;
  const auto file = [](const std::string& path) { return "file://" + path; };  // file:///abs
  const std::pair<const char*, std::string> props[] = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", file(f.identity_ca)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", file(f.identity_certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", file(f.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", file(f.permissions_ca)},
      {"dds.sec.access.builtin.Access-Permissions.governance", file(f.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", file(f.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
  for (const auto& [name, value] : props) qos.properties().properties().emplace_back(name, value);
}

}  // namespace

FastDdsParticipant::FastDdsParticipant(const TransportOptions& options) {
  cached_thread_id();  // links the thread id cache into every program that runs Fast DDS
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos = participant_qos(options);
  add_security(options.security, qos);
  participant_ = factory->create_participant(options.domain, qos);
  if (participant_ == nullptr) throw std::runtime_error("create_participant failed");

  dds::PublisherQos pub_qos = participant_->get_default_publisher_qos();
  dds::SubscriberQos sub_qos = participant_->get_default_subscriber_qos();
  if (!options.partition.empty()) {
    pub_qos.partition().push_back(options.partition.c_str());
    sub_qos.partition().push_back(options.partition.c_str());
  }
  publisher_ = participant_->create_publisher(pub_qos);
  subscriber_ = participant_->create_subscriber(sub_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw std::runtime_error("create_publisher/create_subscriber failed");
  }
}

FastDdsParticipant::~FastDdsParticipant() {
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* FastDdsParticipant::topic(const std::string& name, dds::TopicDataType* type) {
  std::unique_ptr<dds::TopicDataType> owned(type);
  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) {
    if (it->second->get_type_name() != type->getName()) {
      throw std::invalid_argument("topic '" + name + "' already exists with type " +
                                  it->second->get_type_name());
    }
    return it->second;
  }
  const std::string type_name = type->getName();
  if (participant_->find_type(type_name).empty()) {
    // Cyclone 0.10 rejects the type information Fast DDS would attach, and then nothing
    // matches across vendors: publish none (types are matched by name).
    type->auto_fill_type_information(false);
    type->auto_fill_type_object(false);
    dds::TypeSupport support(owned.release());
    if (support.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("register_type " + type_name + " failed");
    }
  }
  dds::Topic* t =
      participant_->create_topic(name, type_name, participant_->get_default_topic_qos());
  if (t == nullptr) throw std::runtime_error("create_topic '" + name + "' failed");
  topics_.emplace(name, t);
  return t;
}

}  // namespace cosim::detail
