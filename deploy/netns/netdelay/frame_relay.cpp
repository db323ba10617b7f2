#include "frame_relay.hpp"

#include <arpa/inet.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <thread>
#include <vector>

#include "link_delay_queue.hpp"

namespace cosim::netns {
namespace {

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

class PacketSocket {
 public:
  explicit PacketSocket(const std::string& ifname) : name_(ifname) {
    fd_ = socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (fd_ < 0) fail("socket(AF_PACKET)");
    index_ = static_cast<int>(if_nametoindex(ifname.c_str()));
    if (index_ == 0) fail("no such interface");
    sockaddr_ll addr{};
    addr.sll_family = AF_PACKET;
    addr.sll_protocol = htons(ETH_P_ALL);
    addr.sll_ifindex = index_;
    if (bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) fail("bind");
    // Every frame on the wire, whatever its destination MAC: the relay is a cable.
    packet_mreq mr{};
    mr.mr_ifindex = index_;
    mr.mr_type = PACKET_MR_PROMISC;
    if (setsockopt(fd_, SOL_PACKET, PACKET_ADD_MEMBERSHIP, &mr, sizeof(mr)) != 0)
      fail("promiscuous mode");
  }
  ~PacketSocket() {
    if (fd_ >= 0) close(fd_);
  }
  PacketSocket(const PacketSocket&) = delete;
  PacketSocket& operator=(const PacketSocket&) = delete;
  int fd() const { return fd_; }
  const std::string& name() const { return name_; }

 private:
  [[noreturn]] void fail(const char* what) {
    const std::string msg =
        "relay: interface '" + name_ + "': " + what + ": " + std::strerror(errno);
    if (fd_ >= 0) close(fd_);
    throw std::runtime_error(msg);
  }
  std::string name_;
  int fd_ = -1;
  int index_ = 0;
};

// One direction: frames read from `in` leave on `out` when due.
void relay_direction(const PacketSocket& in, const PacketSocket& out, LinkDelayQueue queue,
                     const std::atomic<bool>& stop, std::uint64_t& forwarded,
                     std::uint64_t& dropped) {
  std::vector<unsigned char> buf(65536);
  while (!stop.load()) {
    std::int64_t wait_ns = 100'000'000;
    if (const auto next = queue.next_departure()) wait_ns = std::min(wait_ns, *next - now_ns());
    if (wait_ns > 0) {
      pollfd p{in.fd(), POLLIN, 0};
      const timespec ts{static_cast<time_t>(wait_ns / 1'000'000'000), wait_ns % 1'000'000'000};
      const int r = ppoll(&p, 1, &ts, nullptr);
      if (r > 0 && (p.revents & POLLIN)) {
        sockaddr_ll from{};
        socklen_t len = sizeof(from);
        const ssize_t n = recvfrom(in.fd(), buf.data(), buf.size(), MSG_TRUNC,
                                   reinterpret_cast<sockaddr*>(&from), &len);
        if (n > 0 && from.sll_pkttype != PACKET_OUTGOING) {
          if (static_cast<std::size_t>(n) > buf.size()) {
            ++dropped;  // larger than any frame on an MTU-1500 veth with offload off
          } else {
            queue.push(std::vector<unsigned char>(buf.begin(), buf.begin() + n), now_ns());
          }
        }
      }
    }
    const std::int64_t now = now_ns();
    while (auto f = queue.pop_due(now)) {
      if (send(out.fd(), f->bytes.data(), f->bytes.size(), 0) < 0)
        ++dropped;  // the far end went down (a cut link): a cable drops, it does not fail
      else
        ++forwarded;
    }
  }
}

}  // namespace

RelayCounts run_frame_relay(const RelaySettings& s, const std::atomic<bool>& stop) {
  const PacketSocket a(s.if_a), b(s.if_b);
  // The test bed waits for this line before it says the link is up.
  std::fprintf(stderr, "relay %s <-> %s: ready (pid %d)\n", s.if_a.c_str(), s.if_b.c_str(),
               static_cast<int>(getpid()));
  RelayCounts c;
  std::uint64_t dropped_ba = 0;
  std::thread back(relay_direction, std::cref(b), std::cref(a),
                   LinkDelayQueue(s.delay_ns, s.jitter_ns, s.seed + 1), std::cref(stop),
                   std::ref(c.b_to_a), std::ref(dropped_ba));
  relay_direction(a, b, LinkDelayQueue(s.delay_ns, s.jitter_ns, s.seed), stop, c.a_to_b, c.dropped);
  back.join();
  c.dropped += dropped_ba;
  return c;
}

}  // namespace cosim::netns
