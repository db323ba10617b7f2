#pragma once
// The DDS-Security documents of a secured run (issue 14), derived from the scenario's wiring:
// who may publish and subscribe which topic (protocol_topics.hpp), as the governance and
// permissions documents of the DDS Security specification (OMG DDS-SECURITY 1.1, sections
// 9.4.1.2 and 9.4.1.3), which both vendors' builtin Access-Permissions plugin reads.
//
//   a participant   publishes its own output topics (its role's, when the role has standbys:
//                   Scenario::topic_owner) and the protocol topics a participant writes (done,
//                   announcement, event, its alive topic); subscribes to its inputs' topics and
//                   the protocol topics the orchestrator writes to it (the recorder: every data
//                   topic)
//   cosim_orchestrator  publishes grants, roster, run config, admission, shutdown, its
//                   liveliness and swap replies; subscribes to what participants write and to
//                   swap requests
//   cosim_swap      publishes swap requests, subscribes to swap replies, nothing else
//
// Pure: no files, no openssl (pki_command.cpp signs and writes them).
#include <string>
#include <vector>

#include "cosim/core/scenario.hpp"

namespace cosim {

struct IdentityGrants {
  std::string identity;                // a participant name, kOrchestratorIdentity or kSwapIdentity
  std::vector<std::string> publish;    // topic names (or patterns with *)
  std::vector<std::string> subscribe;  // topic names (or patterns with *)
};

// Every identity of the scenario, the tools' first. Throws std::invalid_argument when a
// participant's name is one of the tools' identities, or its service is unknown.
std::vector<IdentityGrants> grants_of(const Scenario& scenario);

// The certificate subject of an identity ("/O=cosim/CN=NAME" for openssl) and the same in the
// permissions document's RFC 4514 form ("CN=NAME,O=cosim").
std::string certificate_subject(const std::string& identity);
std::string permissions_subject(const std::string& identity);

// Unauthenticated participants refused, join access control on, discovery, liveliness and
// every topic's metadata and data encrypted (AES-GCM), read and write access control on.
std::string governance_xml();

// The grant of one identity, valid from `not_before` to `not_after` (xs:dateTime, UTC, e.g.
// "2026-12-21T00:00:00"), default DENY; partitions cosim_* (one per run, topics::partition).
std::string permissions_xml(const IdentityGrants& grants, const std::string& not_before,
                            const std::string& not_after);

}  // namespace cosim
