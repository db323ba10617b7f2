#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace cosim {

// The DDS round-trip benchmark's sample (cosim bench, cosim latency): 64 bytes of fixed
// fields, and `padding` to make it the size a measurement asks for (`--size BYTES`).
struct Ping {
  std::uint64_t seq = 0;
  std::int64_t sent_ns = 0;  // wall clock of the sender, for the bench only
  std::array<std::uint8_t, 48> payload{};
  std::string padding;
  bool operator==(const Ping&) const = default;
};

}  // namespace cosim
