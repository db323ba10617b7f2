#include "udp_probe.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace cosim::netns {
namespace {

class UdpSocket {
 public:
  UdpSocket() : fd_(socket(AF_INET, SOCK_DGRAM, 0)) {
    if (fd_ < 0) throw std::runtime_error(std::string("udp socket: ") + std::strerror(errno));
  }
  ~UdpSocket() { close(fd_); }
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  int fd() const { return fd_; }

 private:
  int fd_;
};

sockaddr_in address_of(const std::string& host, int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1)
    throw std::invalid_argument("not an IPv4 address: '" + host + "'");
  return a;
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

void run_udp_echo(int port, const std::atomic<bool>& stop) {
  UdpSocket s;
  const sockaddr_in any = address_of("0.0.0.0", port);
  if (bind(s.fd(), reinterpret_cast<const sockaddr*>(&any), sizeof(any)) != 0)
    throw std::runtime_error("udp echo: port " + std::to_string(port) + ": " +
                             std::strerror(errno));
  std::vector<char> buf(65536);
  while (!stop.load()) {
    pollfd p{s.fd(), POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    sockaddr_in from{};
    socklen_t len = sizeof(from);
    const ssize_t n =
        recvfrom(s.fd(), buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n > 0)
      sendto(s.fd(), buf.data(), static_cast<std::size_t>(n), 0, reinterpret_cast<sockaddr*>(&from),
             len);
  }
}

nlohmann::json run_udp_ping(const PingSettings& s) {
  if (s.size < 16 || s.size > 60000) throw std::invalid_argument("--size must be in [16, 60000]");
  if (s.count < 1) throw std::invalid_argument("--count must be >= 1");
  UdpSocket sock;
  const sockaddr_in to = address_of(s.address, s.port);
  std::vector<char> out(static_cast<std::size_t>(s.size)), in(65536);
  std::vector<double> rtt_us;
  int lost = 0;
  for (std::uint64_t seq = 0; seq < static_cast<std::uint64_t>(s.count); ++seq) {
    std::memcpy(out.data(), &seq, sizeof(seq));
    const std::int64_t t0 = now_ns();
    sendto(sock.fd(), out.data(), out.size(), 0, reinterpret_cast<const sockaddr*>(&to),
           sizeof(to));
    bool got = false;
    // Wait for this sequence number's echo; a late echo of an earlier one is skipped.
    while (!got) {
      const std::int64_t left_ms = s.timeout_ms - (now_ns() - t0) / 1'000'000;
      if (left_ms <= 0) break;
      pollfd p{sock.fd(), POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left_ms)) <= 0) break;
      const ssize_t n = recv(sock.fd(), in.data(), in.size(), 0);
      std::uint64_t back = 0;
      if (n >= static_cast<ssize_t>(sizeof(back))) std::memcpy(&back, in.data(), sizeof(back));
      if (n > 0 && back == seq) {
        rtt_us.push_back(static_cast<double>(now_ns() - t0) / 1e3);
        got = true;
      }
    }
    if (!got) ++lost;
  }
  nlohmann::json j = {{"address", s.address}, {"size", s.size}, {"count", s.count}, {"lost", lost}};
  if (!rtt_us.empty()) {
    std::sort(rtt_us.begin(), rtt_us.end());
    auto at = [&](double q) {
      return rtt_us[std::min(rtt_us.size() - 1, static_cast<std::size_t>(q * rtt_us.size()))];
    };
    j["rtt_us_min"] = rtt_us.front();
    j["rtt_us_median"] = at(0.5);
    j["rtt_us_mean"] = std::accumulate(rtt_us.begin(), rtt_us.end(), 0.0) / rtt_us.size();
    j["rtt_us_p99"] = at(0.99);
    j["rtt_us_max"] = rtt_us.back();
  }
  return j;
}

}  // namespace cosim::netns
