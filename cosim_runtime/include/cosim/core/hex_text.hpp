#pragma once
// Bytes as hex text, the form binary payloads take inside the protocol's strings (a state blob
// in StepDone/StepGrant, a record batch): both DDS bindings carry them through their string path,
// which cannot hold a NUL byte.
#include <cstdint>
#include <string>
#include <vector>

namespace cosim {

// Appends two lowercase hex digits per byte to `out`.
void append_hex(std::string& out, const std::uint8_t* data, std::size_t size);
// The bytes of hex text; throws std::invalid_argument("WHAT: ...") on an odd length or a
// character that is no hex digit.
std::vector<std::uint8_t> bytes_of_hex(const std::string& hex, const char* what);

}  // namespace cosim
