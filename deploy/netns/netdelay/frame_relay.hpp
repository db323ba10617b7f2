#pragma once
// An L2 delay element between two network interfaces, for link latency between the test bed's
// network namespaces on a kernel without sch_netem (deploy/netns/testbed). It reads every frame
// that arrives on one interface from an AF_PACKET socket and writes it, `delay` later, to the
// other, in both directions, each direction with its own LinkDelayQueue. Frames the relay itself
// sent (PACKET_OUTGOING on the other socket) are never read back. Written by hand: no Debian
// package does this in userspace.
//
// The frames must carry complete checksums: a veth with TX checksum offload leaves UDP checksums
// partial, and a frame copied through a packet socket is then dropped by the receiver, so the
// test bed turns offload off on every veth (ethtool -K IF tx off gro off gso off tso off).
#include <atomic>
#include <cstdint>
#include <string>

namespace cosim::netns {

struct RelaySettings {
  std::string if_a, if_b;
  std::int64_t delay_ns = 0;   // one way, each direction
  std::int64_t jitter_ns = 0;  // + U[0, jitter] per frame, order kept
  std::uint64_t seed = 1;
};

struct RelayCounts {
  std::uint64_t a_to_b = 0, b_to_a = 0, dropped = 0;
};

// Runs until `stop` is set (checked at least every 100 ms); throws std::runtime_error naming the
// interface when a socket cannot be opened or bound.
RelayCounts run_frame_relay(const RelaySettings& s, const std::atomic<bool>& stop);

}  // namespace cosim::netns
