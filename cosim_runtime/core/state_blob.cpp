#include "cosim/core/state_blob.hpp"

#include <stdexcept>

#include "cosim/core/hex_text.hpp"

namespace cosim {
namespace {

constexpr char kMagic[4] = {'C', 'S', 'B', '1'};

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

std::uint32_t get_u32(const std::vector<std::uint8_t>& in, std::size_t& at) {
  if (at + 4 > in.size()) throw std::invalid_argument("state blob truncated");
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in[at + i]) << (8 * i);
  at += 4;
  return v;
}

}  // namespace

std::string encode_state_blob(const StateBlob& blob) {
  if (blob.service.size() > 255) throw std::invalid_argument("state blob: service name too long");
  std::vector<std::uint8_t> bytes(kMagic, kMagic + 4);
  bytes.push_back(static_cast<std::uint8_t>(blob.service.size()));
  bytes.insert(bytes.end(), blob.service.begin(), blob.service.end());
  put_u32(bytes, blob.version);
  put_u32(bytes, static_cast<std::uint32_t>(blob.payload.size()));
  bytes.insert(bytes.end(), blob.payload.begin(), blob.payload.end());
  std::string hex;
  append_hex(hex, bytes.data(), bytes.size());
  return hex;
}

StateBlob decode_state_blob(const std::string& hex) {
  const std::vector<std::uint8_t> bytes = bytes_of_hex(hex, "state blob");
  if (bytes.size() < 5 || !std::equal(kMagic, kMagic + 4, bytes.begin()))
    throw std::invalid_argument("state blob: missing the CSB1 magic");
  std::size_t at = 4;
  const std::size_t name_len = bytes[at++];
  if (at + name_len > bytes.size()) throw std::invalid_argument("state blob truncated");
  StateBlob blob;
  blob.service.assign(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                      bytes.begin() + static_cast<std::ptrdiff_t>(at + name_len));
  at += name_len;
  blob.version = get_u32(bytes, at);
  const std::uint32_t n = get_u32(bytes, at);
  if (at + n != bytes.size()) throw std::invalid_argument("state blob: payload length mismatch");
  blob.payload.assign(bytes.begin() + static_cast<std::ptrdiff_t>(at), bytes.end());
  return blob;
}

}  // namespace cosim
