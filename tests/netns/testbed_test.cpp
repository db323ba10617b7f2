// The network test bed (deploy/netns/testbed) as a user runs it, as root: hosts in namespaces,
// a raw UDP round trip between them, link delay through the userspace relay (no sch_netem
// here), and a teardown that leaves nothing behind. Each test's bed has a name of its own, so
// it never touches another's, and is taken down even when an assertion fails.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_helpers.hpp"
#include "testbed_helpers.hpp"

using namespace cosim::testing;

TEST(Testbed, HostsTalkAndTheDelayedLinkAddsItsDelayEachWay) {
  std::string why;
  if (!can_make_namespaces(why)) GTEST_SKIP() << why;
  Testbed bed("ct" + std::to_string(getpid()));
  auto up = bed.run("up --hosts 3");
  ASSERT_EQ(up.exit_code, 0) << up.output;
  EXPECT_NE(up.output.find("3 hosts (no delay)"), std::string::npos) << up.output;
  EXPECT_EQ(namespaces_named(bed.name()), 4);  // the switch and three hosts
  const auto direct = bed.rtt(1, 2);
  EXPECT_EQ(direct["lost"], 0);
  // A second bed of the same name is refused, naming the way out.
  const auto again = bed.run("up --hosts 2");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find("is up already"), std::string::npos) << again.output;
  ASSERT_EQ(bed.run("down").exit_code, 0);
  EXPECT_EQ(namespaces_named(bed.name()), 0);

  // 5 ms one way between host 2 and the others: a round trip from 1 to 2 crosses the relay
  // twice, so it can never take less than 10 ms; 1 to 3 does not cross it.
  up = bed.run("up --hosts 3 --delay-ms 5 --delay-host 2");
  ASSERT_EQ(up.exit_code, 0) << up.output;
  EXPECT_NE(up.output.find("5 ms one way between host 2 and the others"), std::string::npos);
  const auto delayed = bed.rtt(1, 2), other = bed.rtt(1, 3);
  EXPECT_EQ(delayed["lost"], 0);
  EXPECT_EQ(other["lost"], 0);
  EXPECT_GE(delayed["rtt_us_min"].get<double>(), 10'000.0);
  std::printf(
      "round trip 1-2: %.0f us direct, %.0f us through the 5 ms link (median); 1-3: %.0f "
      "us\n",
      direct["rtt_us_median"].get<double>(), delayed["rtt_us_median"].get<double>(),
      other["rtt_us_median"].get<double>());
  // The relay is ours and goes with the bed.
  const std::string relays = read_file("/run/cosim-testbed/" + bed.name() + "/relays");
  ASSERT_FALSE(relays.empty());
  const int relay = std::stoi(relays);
  EXPECT_EQ(kill(relay, 0), 0);
  ASSERT_EQ(bed.run("down").exit_code, 0);
  // Gone, or at most a zombie that its parent (not us) has not reaped yet.
  const std::string stat = "/proc/" + std::to_string(relay) + "/stat";
  EXPECT_TRUE(!std::filesystem::exists(stat) || read_file(stat).find(") Z ") != std::string::npos)
      << "relay " << relay << " still running after down";
  EXPECT_EQ(namespaces_named(bed.name()), 0);
  EXPECT_FALSE(std::filesystem::exists("/run/cosim-testbed/" + bed.name()));
  EXPECT_NE(bed.run("status").output.find("down"), std::string::npos);
}

TEST(Testbed, EveryPairDelayedWithJitter) {
  std::string why;
  if (!can_make_namespaces(why)) GTEST_SKIP() << why;
  Testbed bed("cj" + std::to_string(getpid()));
  const auto up = bed.run("up --hosts 2 --delay-ms 4 --jitter-ms 1");
  ASSERT_EQ(up.exit_code, 0) << up.output;
  EXPECT_NE(up.output.find("4 ms one way between every pair of hosts, + U[0, 1] ms jitter"),
            std::string::npos)
      << up.output;
  // Each host's link holds a frame 2 ms (+ jitter) each way: a round trip crosses four times.
  const auto r = bed.rtt(1, 2);
  EXPECT_EQ(r["lost"], 0);
  EXPECT_GE(r["rtt_us_min"].get<double>(), 8'000.0);
}

TEST(Testbed, BadArgumentsAreOneLineAndMakeNothing) {
  for (const std::string args : {"up --name Bad_Name", "up --hosts 1 --name cbad",
                                 "up --hosts 3 --delay-host 7 --name cbad", "rtt 1 --name cbad"}) {
    const auto r = run_command(testbed() + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find("testbed: "), std::string::npos) << r.output;
  }
  EXPECT_EQ(namespaces_named("cbad"), 0);
}
