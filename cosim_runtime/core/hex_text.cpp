#include "cosim/core/hex_text.hpp"

#include <array>
#include <stdexcept>

namespace cosim {
namespace {

// The value of each character as a hex digit, or 0x10 for one that is none: a whole batch is
// decoded without a branch per character and checked once at the end (the recorder decodes
// every recorded sample: with a branch per character this was a quarter of its CPU).
constexpr std::array<std::uint8_t, 256> kDigitValue = [] {
  std::array<std::uint8_t, 256> t{};
  t.fill(0x10);
  for (int c = '0'; c <= '9'; ++c) t[c] = static_cast<std::uint8_t>(c - '0');
  for (int c = 'a'; c <= 'f'; ++c) t[c] = static_cast<std::uint8_t>(c - 'a' + 10);
  for (int c = 'A'; c <= 'F'; ++c) t[c] = static_cast<std::uint8_t>(c - 'A' + 10);
  return t;
}();

}  // namespace

void append_hex(std::string& out, const std::uint8_t* data, std::size_t size) {
  static constexpr char kDigits[] = "0123456789abcdef";
  const std::size_t at = out.size();
  out.resize(at + 2 * size);
  char* p = out.data() + at;
  for (std::size_t i = 0; i < size; ++i) {
    p[2 * i] = kDigits[data[i] >> 4];
    p[2 * i + 1] = kDigits[data[i] & 0xf];
  }
}

std::vector<std::uint8_t> bytes_of_hex(const std::string& hex, const char* what) {
  if (hex.size() % 2 != 0)
    throw std::invalid_argument(std::string(what) + ": odd number of hex digits");
  std::vector<std::uint8_t> bytes(hex.size() / 2);
  const auto* p = reinterpret_cast<const unsigned char*>(hex.data());
  std::uint8_t bad = 0;  // bit 4 set once any character was no hex digit
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const std::uint8_t hi = kDigitValue[p[2 * i]], lo = kDigitValue[p[2 * i + 1]];
    bad |= hi | lo;
    bytes[i] = static_cast<std::uint8_t>(hi << 4 | (lo & 0xf));
  }
  if (bad & 0x10) throw std::invalid_argument(std::string(what) + ": not hex text");
  return bytes;
}

}  // namespace cosim
