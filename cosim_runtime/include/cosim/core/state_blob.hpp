#pragma once
// The envelope of a participant's internal state when a swap or a failover hands it from one
// instance of a role to another: which service wrote it, that service's own state-format
// version, and the service's opaque bytes. The incoming instance imports it only when both the
// service and the version match; anything else starts from the current measurement.
//
// Binary layout (little-endian): "CSB1", u8 service-name length, the name, u32 version,
// u32 payload length, the payload. It travels in StepDone.state / StepGrant.handover as hex
// text, so both DDS bindings carry it through their string path (a blob is tens of bytes).
#include <cstdint>
#include <string>
#include <vector>

namespace cosim {

struct StateBlob {
  std::string service;
  std::uint32_t version = 0;
  std::vector<std::uint8_t> payload;
  bool operator==(const StateBlob&) const = default;
};

std::string encode_state_blob(const StateBlob& blob);
// Throws std::invalid_argument naming what is wrong (not hex, bad magic, truncated).
StateBlob decode_state_blob(const std::string& hex);
// Bytes of the blob a hex text carries (for the manifest's handover_bytes).
inline std::size_t state_blob_bytes(const std::string& hex) { return hex.size() / 2; }

}  // namespace cosim
