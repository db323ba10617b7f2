// cosim_netdelay: the test bed's network tools (deploy/netns/testbed runs them inside its
// namespaces): `relay` is the L2 delay element between two interfaces, `echo` and `ping` measure
// the raw UDP round trip of a link.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "cosim/core/command_line.hpp"
#include "frame_relay.hpp"
#include "udp_probe.hpp"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Test-bed network tools: an L2 delay relay between two interfaces, a UDP echo "
      "and a UDP round-trip probe (run inside the test bed's namespaces)"};
  app.require_subcommand(1);

  cosim::netns::RelaySettings relay;
  double delay_ms = 0, jitter_ms = 0;
  auto* r = app.add_subcommand("relay",
                               "forward frames between two interfaces, each direction "
                               "delayed (until SIGTERM)");
  r->add_option("--a", relay.if_a, "first interface")->required();
  r->add_option("--b", relay.if_b, "second interface")->required();
  r->add_option("--delay-ms", delay_ms, "one-way delay of each direction, ms")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  r->add_option("--jitter-ms", jitter_ms, "plus a uniform jitter in [0, J] ms (order kept)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  r->add_option("--seed", relay.seed, "seed of the jitter")->capture_default_str();

  int echo_port = 47000;
  auto* e = app.add_subcommand("echo", "echo UDP datagrams back to their sender (until SIGTERM)");
  e->add_option("--port", echo_port, "UDP port")->capture_default_str();

  cosim::netns::PingSettings ping;
  auto* p = app.add_subcommand("ping", "UDP round trips to an echo; JSON percentiles on stdout");
  p->add_option("--to", ping.address, "IPv4 address of the echo")->required();
  p->add_option("--port", ping.port, "UDP port")->capture_default_str();
  p->add_option("--count", ping.count, "round trips")->capture_default_str();
  p->add_option("--size", ping.size, "bytes per datagram")->capture_default_str();

  if (const auto stop = cosim::parse_command_line(app, argc, argv, 2)) return *stop;
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  try {
    if (*r) {
      relay.delay_ns = static_cast<std::int64_t>(delay_ms * 1e6);
      relay.jitter_ns = static_cast<std::int64_t>(jitter_ms * 1e6);
      const auto c = cosim::netns::run_frame_relay(relay, g_stop);
      std::fprintf(
          stderr, "relay %s <-> %s: %llu frames a->b, %llu b->a, %llu dropped\n",
          relay.if_a.c_str(), relay.if_b.c_str(), static_cast<unsigned long long>(c.a_to_b),
          static_cast<unsigned long long>(c.b_to_a), static_cast<unsigned long long>(c.dropped));
    } else if (*e) {
      cosim::netns::run_udp_echo(echo_port, g_stop);
    } else if (*p) {
      std::cout << cosim::netns::run_udp_ping(ping).dump(2) << "\n";
    }
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "cosim_netdelay: %s\n", ex.what());
    return 1;
  }
  return 0;
}
