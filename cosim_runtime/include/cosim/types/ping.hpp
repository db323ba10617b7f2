#pragma once
#include <array>
#include <cstdint>

namespace cosim {

// 64-byte payload for the DDS round-trip benchmark (cosim bench).
struct Ping {
  std::uint64_t seq = 0;
  std::int64_t sent_ns = 0;  // wall clock of the sender, for the bench only
  std::array<std::uint8_t, 48> payload{};
  bool operator==(const Ping&) const = default;
};

}  // namespace cosim
