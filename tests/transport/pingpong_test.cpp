// cosim_pingpong end to end (two processes) and cosim_udp_ring (three): the JSON they print is
// complete and plausible.
// Wall-clock figures are never asserted, only that they are positive.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <utility>

namespace {

struct Pair {
  const char* ping;
  const char* echo;
};

class TransportPingPong : public ::testing::TestWithParam<Pair> {};

void PrintTo(const Pair& p, std::ostream* os) { *os << p.ping << "->" << p.echo; }

std::string pair_name(const ::testing::TestParamInfo<Pair>& p) {
  return std::string(p.param.ping) + "_" + p.param.echo;
}

// `command`'s exit status (pclose's) and its output.
std::pair<int, std::string> run_with_status(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, out};
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  return {pclose(pipe), out};
}

std::string run(const std::string& command) {
  const auto [status, out] = run_with_status(command);
  EXPECT_EQ(status, 0) << command;
  return out;
}

std::string bin_dir() {
  // $COSIM_BIN_DIR overrides the build tree's bin directory (e.g. to test an installed tree).
  const char* env = std::getenv("COSIM_BIN_DIR");
  return (env != nullptr && *env != '\0') ? env : COSIM_DEFAULT_BIN_DIR;
}

TEST_P(TransportPingPong, PrintsTheSummary) {
  const std::string out = run(bin_dir() + "/cosim_pingpong --ping-dds " + GetParam().ping +
                              " --echo-dds " + GetParam().echo + " --count 200 --warmup 20");
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("ping_vendor"), GetParam().ping);
  EXPECT_EQ(j.at("echo_vendor"), GetParam().echo);
  EXPECT_EQ(j.at("count"), 200);
  for (const char* k : {"rtt_us_median", "rtt_us_mean", "rtt_us_p99"}) {
    EXPECT_GT(j.at(k).get<double>(), 0.0) << k;
  }
}

// `cosim latency --size` (issue 13): samples far over one UDP datagram (fragmented by both
// vendors) come back whole, between any pair of vendors.
TEST_P(TransportPingPong, CarriesA256KiBSampleBothWays) {
  const std::string out =
      run(bin_dir() + "/cosim_pingpong --ping-dds " + GetParam().ping + " --echo-dds " +
          GetParam().echo + " --count 20 --warmup 2 --size 262144");
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("size_bytes"), 262144);
  EXPECT_EQ(j.at("count"), 20);
  EXPECT_EQ(j.at("mismatched"), 0);
}

TEST(TransportPingPongSize, RefusesASizeBelowTheFixedFields) {
  const auto [status, out] = run_with_status(bin_dir() + "/cosim_pingpong --size 10 2>&1");
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("--size"), std::string::npos) << out;
}

// cosim_udp_ring (the floor `cosim bench` sets under a chain of hops): every round comes back
// around a ring of 3 processes, and the summary's order statistics are in order.
TEST(UdpRing, TimesEveryRoundAroundThreeProcesses) {
  const std::string out = run(bin_dir() + "/cosim_udp_ring --hops 3 --rounds 300 --warmup 10");
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("hops"), 3);
  EXPECT_EQ(j.at("count"), 300);
  EXPECT_EQ(j.at("size_bytes"), 64);
  const double min = j.at("rtt_us_min"), median = j.at("rtt_us_median");
  const double p99 = j.at("rtt_us_p99"), max = j.at("rtt_us_max");
  EXPECT_GT(min, 0.0);
  EXPECT_LE(min, median);
  EXPECT_LE(median, p99);
  EXPECT_LE(p99, max);
}

TEST(UdpRing, RefusesARingOfOneProcess) {
  const auto [status, out] = run_with_status(bin_dir() + "/cosim_udp_ring --hops 1 2>&1");
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("--hops"), std::string::npos) << out;
}

INSTANTIATE_TEST_SUITE_P(Vendors, TransportPingPong,
                         ::testing::Values(Pair{"cyclone", "cyclone"}, Pair{"fast", "cyclone"},
                                           Pair{"fast", "fast"}, Pair{"cyclone", "fast"}),
                         pair_name);

}  // namespace
