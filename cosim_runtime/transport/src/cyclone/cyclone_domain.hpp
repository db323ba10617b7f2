#pragma once
// A Cyclone domain configured from the vendor XML, shared by every Cyclone transport of the
// process on that domain id (Cyclone allows one explicit dds_create_domain per id and process).
// Config order: options.config_file, else CYCLONEDDS_URI (Cyclone reads it itself), else
// deploy/dds/cyclonedds.xml next to the binaries.
#include <dds/dds.h>

#include <cstdint>
#include <memory>
#include <string>

namespace cosim::detail {

class CycloneDomain {
 public:
  // The live domain for `id`, created on first use with `config_file` (may be empty).
  static std::shared_ptr<CycloneDomain> acquire(std::uint32_t id, const std::string& config_file);

  CycloneDomain(std::uint32_t id, const std::string& config_xml);
  ~CycloneDomain();
  CycloneDomain(const CycloneDomain&) = delete;
  CycloneDomain& operator=(const CycloneDomain&) = delete;

 private:
  dds_entity_t domain_ = 0;  // 0: not created by us (implicit, from CYCLONEDDS_URI)
};

}  // namespace cosim::detail
