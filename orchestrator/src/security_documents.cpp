#include "cosim/orchestrator/security_documents.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "cosim/core/protocol_topics.hpp"
#include "cosim/core/security_dir.hpp"
#include "cosim/core/service_catalog.hpp"

namespace cosim {
namespace {

// Every DDS domain id a run may use (0..230, the RTPS port mapping's range).
constexpr const char* kDomains =
    "<domains><id_range><min>0</min><max>230</max></id_range></domains>";

void add(std::vector<std::string>& v, const std::string& topic) {
  if (std::find(v.begin(), v.end(), topic) == v.end()) v.push_back(topic);
}

void topics_xml(std::ostringstream& x, const char* what, const std::vector<std::string>& topics) {
  if (topics.empty()) return;
  x << "        <" << what << ">\n          <topics>\n";
  for (const auto& t : topics) x << "            <topic>" << t << "</topic>\n";
  x << "          </topics>\n"
       "          <partitions><partition>"
    << topics::partition("*") << "</partition></partitions>\n        </" << what << ">\n";
}

}  // namespace

std::vector<IdentityGrants> grants_of(const Scenario& sc) {
  std::vector<IdentityGrants> out;
  IdentityGrants orch{kOrchestratorIdentity, {}, {}};
  for (const auto& t : {topics::kRunConfig, topics::kOrchestrator, topics::kOrchestratorAlive,
                        topics::kAdmission, topics::kRoster, topics::kShutdown, topics::kSwapReply})
    add(orch.publish, t);
  add(orch.publish, topics::grant("*"));
  for (const auto& t : {topics::kAnnouncement, topics::kDone, topics::kEvent, topics::kSwapRequest,
                        topics::kOrchestrator, topics::kRunConfig})
    add(orch.subscribe, t);
  add(orch.subscribe, topics::alive("*"));
  out.push_back(std::move(orch));
  // It reads the run's configuration for the step length when given a run id.
  out.push_back({kSwapIdentity, {topics::kSwapRequest}, {topics::kSwapReply, topics::kRunConfig}});

  for (const auto& p : sc.participants) {
    if (p.name == kOrchestratorIdentity || p.name == kSwapIdentity)
      throw std::invalid_argument("participant '" + p.name + "': the name is the identity of " +
                                  (p.name == kSwapIdentity ? "`cosim swap`" : "the orchestrator") +
                                  " in a secured run; rename the participant");
    const ServiceSpec* svc = find_service(p.service);
    if (!svc)
      throw std::invalid_argument("participant '" + p.name + "': unknown service '" + p.service +
                                  "'");
    IdentityGrants g{p.name, {}, {}};
    const std::string owner = sc.topic_owner(p.name);
    for (const auto& o : svc->outputs) add(g.publish, topics::data(owner, o.name));
    for (const auto& t : {topics::kAnnouncement, topics::kDone, topics::kEvent}) add(g.publish, t);
    add(g.publish, topics::alive(p.name));
    add(g.publish, topics::record(p.name));  // its record batches, recorded or not
    for (const auto& t : {topics::kRunConfig, topics::kOrchestrator, topics::kOrchestratorAlive,
                          topics::kAdmission, topics::kRoster, topics::kShutdown})
      add(g.subscribe, t);
    add(g.subscribe, topics::grant(p.name));
    if (svc->records_signals)
      add(g.subscribe, topics::record("*"));  // a recorder reads record batches only
    else
      for (const auto& w : p.inputs)
        add(g.subscribe, topics::data(sc.topic_owner(w.source), w.port));
    out.push_back(std::move(g));
  }
  return out;
}

std::string certificate_subject(const std::string& identity) { return "/O=cosim/CN=" + identity; }
std::string permissions_subject(const std::string& identity) {
  return "CN=" + identity + ",O=cosim";
}

std::string governance_xml() {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<!-- DDS-Security governance of a cosim run: written by `cosim pki init` "
       "(security_documents.hpp). -->\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
       "omg_shared_ca_governance.xsd\">\n"
       "  <domain_access_rules>\n"
       "    <domain_rule>\n"
       "      "
    << kDomains
    << "\n"
       "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
       "      <enable_join_access_control>true</enable_join_access_control>\n"
       "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
       "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
       "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
       "      <topic_access_rules>\n"
       "        <topic_rule>\n"
       "          <topic_expression>*</topic_expression>\n"
       "          <enable_discovery_protection>true</enable_discovery_protection>\n"
       "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
       "          <enable_read_access_control>true</enable_read_access_control>\n"
       "          <enable_write_access_control>true</enable_write_access_control>\n"
       "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
       "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
       "        </topic_rule>\n"
       "      </topic_access_rules>\n"
       "    </domain_rule>\n"
       "  </domain_access_rules>\n"
       "</dds>\n";
  return x.str();
}

std::string permissions_xml(const IdentityGrants& g, const std::string& not_before,
                            const std::string& not_after) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<!-- DDS-Security permissions of '"
    << g.identity
    << "' in a cosim run: written by `cosim pki init` from the scenario's wiring "
       "(security_documents.hpp). -->\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
       "omg_shared_ca_permissions.xsd\">\n"
       "  <permissions>\n"
       "    <grant name=\""
    << g.identity << "\">\n      <subject_name>" << permissions_subject(g.identity)
    << "</subject_name>\n      <validity>\n        <not_before>" << not_before
    << "</not_before>\n        <not_after>" << not_after
    << "</not_after>\n      </validity>\n      <allow_rule>\n        " << kDomains << "\n";
  topics_xml(x, "publish", g.publish);
  topics_xml(x, "subscribe", g.subscribe);
  x << "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n  </permissions>\n"
       "</dds>\n";
  return x.str();
}

}  // namespace cosim
