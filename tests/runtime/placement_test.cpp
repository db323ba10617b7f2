// Placement on several hosts (issue 13), without a network: the scenario's `hosts:` and each
// participant's `host:` as `cosim validate` checks them, and the per-host DDS configuration a
// multi-host run writes (dds_host_config.hpp): unicast peers, own address, no multicast.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cosim/core/step_graph.hpp"
#include "cosim/orchestrator/dds_host_config.hpp"

namespace cosim {
namespace {

const char* kPlaced = R"(name: placed
step: 5ms
duration: 1s
hosts:
  plant_host: {address: 10.77.0.2, launch: ip netns exec cosimtb-h2}
  ctl_host: {address: 10.77.0.3}
participants:
  plant:
    service: cmg_plant
    host: plant_host
    inputs: {command: controller.command}
  sensor:
    service: cmg_sensor
    inputs: {state: plant.state}
  controller:
    service: cmg_time_optimal
    host: ctl_host
    inputs: {measurement: sensor.measurement}
)";

Scenario placed(const std::vector<std::string>& sets = {}) {
  std::vector<Override> ov;
  for (const auto& s : sets) ov.push_back(parse_override(s));
  Scenario sc = parse_scenario(kPlaced, "placed.yaml", ov);
  StepGraph::build(sc);
  return sc;
}

std::string error_of(const std::vector<std::string>& sets) {
  try {
    placed(sets);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Placement, HostsAndPlacementParse) {
  const Scenario sc = placed();
  ASSERT_EQ(sc.hosts.size(), 2u);
  EXPECT_EQ(sc.find_host("plant_host")->address, "10.77.0.2");
  EXPECT_EQ(sc.find_host("plant_host")->launch, "ip netns exec cosimtb-h2");
  EXPECT_EQ(sc.find_host("ctl_host")->launch, "");  // its participants are started by hand
  EXPECT_EQ(sc.find("plant")->host, "plant_host");
  EXPECT_EQ(sc.find("controller")->host, "ctl_host");
  // Without `host:` a participant runs where the orchestrator runs.
  EXPECT_EQ(placed({"controller.host=null"}).find("controller")->host, "");
}

TEST(Placement, BadHostsAreOneLineNamingTheKey) {
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"controller.host=lab_pc"}, "'lab_pc' is not in hosts: (known: plant_host, ctl_host)"},
      {{"hosts.ctl_host.address=10.77.0.300"}, "must be an IPv4 address"},
      {{"hosts.ctl_host.address=10.77.0.2"}, "is also host 'plant_host''s address"},
      {{"hosts.ctl_host.port=22"}, "is not a host setting (known: address, launch)"},
      {{"hosts.ctl_host={launch: ssh lab}"}, "host 'ctl_host': missing 'address'"},
      {{"hosts=[10.77.0.2]"}, "hosts: expected a mapping"},
  };
  for (const auto& [sets, part] : cases) {
    const std::string e = error_of(sets);
    EXPECT_NE(e.find(part), std::string::npos) << sets.front() << ": '" << e << "'";
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(Placement, EachHostGetsItsOwnAddressAndEveryPeer) {
  const std::string c = cyclone_host_config("10.77.0.2", {"10.77.0.2", "10.77.0.3"});
  EXPECT_NE(c.find("<NetworkInterface address=\"10.77.0.2\"/>"), std::string::npos);
  EXPECT_NE(c.find("<Peer address=\"10.77.0.2\"/>"), std::string::npos);
  EXPECT_NE(c.find("<Peer address=\"10.77.0.3\"/>"), std::string::npos);
  EXPECT_NE(c.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(c.find("<MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>"), std::string::npos);
  const std::string f = fastdds_host_config("10.77.0.3", {"10.77.0.2", "10.77.0.3"});
  EXPECT_NE(f.find("<interfaceWhiteList>\n          <address>10.77.0.3</address>"),
            std::string::npos);
  EXPECT_NE(f.find("<address>10.77.0.2</address></udpv4>"), std::string::npos);
  EXPECT_NE(f.find("<avoid_builtin_multicast>true</avoid_builtin_multicast>"), std::string::npos);
  EXPECT_NE(f.find("profile_name=\"cosim_participant\""), std::string::npos);

  const std::string dir =
      (std::filesystem::temp_directory_path() / ("placement_" + std::to_string(getpid()))).string();
  const auto files = write_dds_host_configs(placed(), dir);
  ASSERT_EQ(files.size(), 2u);
  std::ifstream in(files.at("ctl_host").cyclone);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("<NetworkInterface address=\"10.77.0.3\"/>"), std::string::npos);
  const auto env = files.at("ctl_host").environment();
  EXPECT_EQ(env.front(), "CYCLONEDDS_URI=file://" + files.at("ctl_host").cyclone);
  std::filesystem::remove_all(dir);
}

TEST(Placement, TheLocalHostIsTheOneWithOneOfThisMachinesAddresses) {
  EXPECT_FALSE(local_host_of(placed()).has_value());  // no 10.77.0.x here
  EXPECT_EQ(local_host_of(placed({"hosts.ctl_host.address=127.0.0.1"})), "ctl_host");
}

}  // namespace
}  // namespace cosim
