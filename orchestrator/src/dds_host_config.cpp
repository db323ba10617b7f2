#include "cosim/orchestrator/dds_host_config.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace cosim {

std::string cyclone_host_config(const std::string& own_address,
                                const std::vector<std::string>& peers) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<!-- Cyclone DDS 0.10, one host of a multi-host run: written by cosim run "
       "(dds_host_config.hpp). -->\n"
       "<CycloneDDS xmlns=\"https://cdds.io/config\">\n"
       "  <Domain Id=\"any\">\n"
       "    <General>\n"
       "      <Interfaces>\n"
       "        <NetworkInterface address=\""
    << own_address
    << "\"/>\n"
       "      </Interfaces>\n"
       "      <AllowMulticast>false</AllowMulticast>\n"
       "    </General>\n"
       "    <Discovery>\n"
       "      <ParticipantIndex>auto</ParticipantIndex>\n"
       "      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>\n"
       "      <Peers>\n";
  for (const auto& p : peers) x << "        <Peer address=\"" << p << "\"/>\n";
  x << "      </Peers>\n"
       "    </Discovery>\n"
       "  </Domain>\n"
       "</CycloneDDS>\n";
  return x.str();
}

std::string fastdds_host_config(const std::string& own_address,
                                const std::vector<std::string>& peers) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<!-- Fast DDS 2.9, one host of a multi-host run: written by cosim run "
       "(dds_host_config.hpp). -->\n"
       "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\">\n"
       "  <profiles>\n"
       "    <transport_descriptors>\n"
       "      <transport_descriptor>\n"
       "        <transport_id>cosim_udp_host</transport_id>\n"
       "        <type>UDPv4</type>\n"
       "        <maxInitialPeersRange>60</maxInitialPeersRange>\n"
       "        <interfaceWhiteList>\n"
       "          <address>"
    << own_address
    << "</address>\n"
       "        </interfaceWhiteList>\n"
       "      </transport_descriptor>\n"
       "    </transport_descriptors>\n"
       "    <participant profile_name=\"cosim_participant\" is_default_profile=\"true\">\n"
       "      <rtps>\n"
       "        <builtin>\n"
       "          <initialPeersList>\n";
  for (const auto& p : peers)
    x << "            <locator><udpv4><address>" << p << "</address></udpv4></locator>\n";
  x << "          </initialPeersList>\n"
       "          <avoid_builtin_multicast>true</avoid_builtin_multicast>\n"
       "        </builtin>\n"
       "        <userTransports>\n"
       "          <transport_id>cosim_udp_host</transport_id>\n"
       "        </userTransports>\n"
       "        <useBuiltinTransports>false</useBuiltinTransports>\n"
       "      </rtps>\n"
       "    </participant>\n"
       "  </profiles>\n"
       "</dds>\n";
  return x.str();
}

std::vector<std::string> DdsHostFiles::environment() const {
  return {"CYCLONEDDS_URI=file://" + cyclone, "FASTRTPS_DEFAULT_PROFILES_FILE=" + fastdds,
          "FASTDDS_DEFAULT_PROFILES_FILE=" + fastdds};
}

std::vector<std::string> launch_words(const HostSpec& h, const DdsHostFiles& f) {
  std::vector<std::string> words;
  std::istringstream in(h.launch);
  for (std::string w; in >> w;) words.push_back(w);
  words.push_back("env");
  for (const auto& v : f.environment()) words.push_back(v);
  return words;
}

namespace {

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write the DDS configuration " + p.string());
}

}  // namespace

std::map<std::string, DdsHostFiles> write_dds_host_configs(const Scenario& sc,
                                                           const std::string& run_dir) {
  std::vector<std::string> peers;
  for (const auto& h : sc.hosts) peers.push_back(h.address);
  std::map<std::string, DdsHostFiles> files;
  for (const auto& h : sc.hosts) {
    const fs::path dir = fs::absolute(fs::path(run_dir) / "dds" / h.name);
    fs::create_directories(dir);
    DdsHostFiles f{(dir / "cyclonedds.xml").string(), (dir / "fastdds_profiles.xml").string()};
    write_text(f.cyclone, cyclone_host_config(h.address, peers));
    write_text(f.fastdds, fastdds_host_config(h.address, peers));
    files[h.name] = f;
  }
  return files;
}

std::optional<std::string> local_host_of(const Scenario& sc) {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return std::nullopt;
  std::optional<std::string> found;
  for (ifaddrs* a = list; a && !found; a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN] = {};
    const auto* in = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
    if (!inet_ntop(AF_INET, &in->sin_addr, text, sizeof(text))) continue;
    for (const auto& h : sc.hosts)
      if (h.address == text) found = h.name;
  }
  freeifaddrs(list);
  return found;
}

}  // namespace cosim
