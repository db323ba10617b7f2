// cosim_udp_ring: the time a 64-byte datagram takes around a ring of N processes over loopback
// UDP, with no DDS and no computation. It is the floor under a lock-step chain of N one-way
// hops on this machine: whatever runs the chain (Cyclone, Fast DDS, our runtime) adds to it.
// With --hops 2 the ring is a raw UDP round trip, to set beside cosim_pingpong's DDS one.
//
//   cosim_udp_ring [--hops N] [--rounds R] [--warmup W] [--size BYTES]
//
// Written by hand: it measures the kernel's path (sendto, the loopback device, the wake-up of
// the receiving process, recv), which no library wraps without adding its own. Every member's
// socket is bound to 127.0.0.1 on a port the kernel picks, before the members are forked, so
// each knows where to send. The first member times each round; the others forward what they
// receive, and stop on a datagram whose first byte is kStop. Prints one JSON object on stdout
// (the fields of cosim_pingpong's summary, plus hops and size_bytes).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "round_trip_summary.hpp"

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint8_t kRound = 1;
constexpr std::uint8_t kStop = 2;

// One member's socket and the address the member before it sends to.
struct Member {
  int fd = -1;
  sockaddr_in addr{};
};

Member bind_member() {
  Member m;
  m.fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (m.fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  m.addr.sin_family = AF_INET;
  m.addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  m.addr.sin_port = 0;
  if (bind(m.fd, reinterpret_cast<sockaddr*>(&m.addr), sizeof m.addr) != 0)
    throw std::runtime_error(std::string("bind 127.0.0.1: ") + std::strerror(errno));
  socklen_t len = sizeof m.addr;
  getsockname(m.fd, reinterpret_cast<sockaddr*>(&m.addr), &len);
  // A datagram lost on loopback (it does not happen here, but a full socket buffer could) must
  // not hang the ring: every receive gives up after 5 s.
  timeval tv{5, 0};
  setsockopt(m.fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  return m;
}

bool send_to(const Member& from, const Member& to, std::vector<std::uint8_t>& buf) {
  return sendto(from.fd, buf.data(), buf.size(), 0, reinterpret_cast<const sockaddr*>(&to.addr),
                sizeof to.addr) == static_cast<ssize_t>(buf.size());
}

bool receive(const Member& m, std::vector<std::uint8_t>& buf) {
  return recv(m.fd, buf.data(), buf.size(), 0) > 0;
}

// A forwarding member: until the stop datagram (which it also passes on) or a timeout.
[[noreturn]] void forward(const std::vector<Member>& ring, std::size_t i, std::size_t size,
                          pid_t parent) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the timing member
  if (getppid() != parent) _exit(1);
  std::vector<std::uint8_t> buf(size);
  const Member& next = ring[(i + 1) % ring.size()];
  for (;;) {
    if (!receive(ring[i], buf)) _exit(1);
    if (!send_to(ring[i], next, buf)) _exit(1);
    if (buf[0] == kStop) _exit(0);
  }
}

int run_ring(int hops, int rounds, int warmup, std::size_t size) {
  std::vector<Member> ring;
  for (int i = 0; i < hops; ++i) ring.push_back(bind_member());
  std::vector<pid_t> members;
  const pid_t self = getpid();
  for (std::size_t i = 1; i < ring.size(); ++i) {
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) forward(ring, i, size, self);
    members.push_back(pid);
  }
  std::vector<std::uint8_t> buf(size, 0);
  std::vector<double> round_us;
  round_us.reserve(static_cast<std::size_t>(rounds));
  bool ok = true;
  for (int r = 0; r < warmup + rounds && ok; ++r) {
    buf[0] = kRound;
    const auto t0 = Clock::now();
    ok = send_to(ring[0], ring[1], buf) && receive(ring[0], buf);
    const auto t1 = Clock::now();
    if (ok && r >= warmup)
      round_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  buf[0] = kStop;
  if (ok) ok = send_to(ring[0], ring[1], buf) && receive(ring[0], buf);
  for (const pid_t pid : members) {
    if (!ok) kill(pid, SIGKILL);  // only our own children
    waitpid(pid, nullptr, 0);
  }
  for (const auto& m : ring) close(m.fd);
  if (!ok) {
    std::cerr << "cosim_udp_ring: a datagram did not come around the ring within 5 s\n";
    return 1;
  }
  nlohmann::json j = cosim::tools::round_trip_summary(std::move(round_us));
  j["hops"] = hops;
  j["size_bytes"] = size;
  std::cout << j.dump() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "time around a ring of N processes over loopback UDP, no DDS: the floor under a chain of "
      "N one-way hops (N = 2: a raw UDP round trip)"};
  int hops = 3;
  int rounds = 2000;
  int warmup = 200;
  std::size_t size = 64;
  app.add_option("--hops", hops, "processes in the ring (= one-way hops per round)")
      ->check(CLI::Range(2, 64))
      ->capture_default_str();
  app.add_option("--rounds", rounds, "measured rounds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--warmup", warmup, "rounds before measuring")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--size", size, "datagram bytes")
      ->check(CLI::Range(1, 65000))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return run_ring(hops, rounds, warmup, size);
  } catch (const std::exception& e) {
    std::cerr << "cosim_udp_ring: " << e.what() << "\n";
    return 1;
  }
}
