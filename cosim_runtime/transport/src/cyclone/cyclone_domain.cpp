#include "cyclone/cyclone_domain.hpp"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>

#include "config_path.hpp"

namespace cosim::detail {

namespace {

// The XML text to configure the domain with, or "" to leave it to Cyclone (CYCLONEDDS_URI).
std::string config_xml(const std::string& config_file) {
  if (!config_file.empty()) return read_file(config_file);
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (uri != nullptr && *uri != '\0') return {};
  if (auto deployed = default_dds_config("cyclonedds.xml")) return read_file(*deployed);
  std::fprintf(stderr,
               "cosim transport (cyclone): no deploy/dds/cyclonedds.xml next to the binaries; "
               "using Cyclone defaults (cross-vendor discovery may be slow)\n");
  return {};
}

}  // namespace

std::shared_ptr<CycloneDomain> CycloneDomain::acquire(std::uint32_t id,
                                                      const std::string& config_file) {
  static std::mutex mutex;
  static std::map<std::uint32_t, std::weak_ptr<CycloneDomain>> domains;
  std::lock_guard lock(mutex);
  if (auto live = domains[id].lock()) return live;
  auto created = std::make_shared<CycloneDomain>(id, config_xml(config_file));
  domains[id] = created;
  return created;
}

CycloneDomain::CycloneDomain(std::uint32_t id, const std::string& config_xml) {
  if (config_xml.empty()) return;
  const dds_entity_t d = dds_create_domain(id, config_xml.c_str());
  if (d == DDS_RETCODE_PRECONDITION_NOT_MET) return;  // exists already: someone else's config
  if (d < 0) {
    throw std::runtime_error(std::string("dds_create_domain failed: ") + dds_strretcode(d));
  }
  domain_ = d;
}

CycloneDomain::~CycloneDomain() {
  if (domain_ > 0) dds_delete(domain_);
}

}  // namespace cosim::detail
