#pragma once
// The security directory of a secured run (issue 14), as `cosim pki init DIR` writes it and
// every process of the run reads it:
//
//   DIR/ca/identity_ca.pem             the run's CA certificate (identities and documents)
//   DIR/ca/identity_ca_key.pem         its private key (only `cosim pki` reads it)
//   DIR/governance.xml, governance.p7s the governance document, and signed by the CA
//   DIR/identities/NAME/identity.pem   NAME's certificate (subject CN=NAME, O=cosim)
//   DIR/identities/NAME/identity_key.pem
//   DIR/identities/NAME/permissions.xml, permissions.p7s
//
// NAME is a participant's name, or one of the tools' identities below.
#include <optional>
#include <string>

#include "cosim/transport/transport.hpp"

namespace cosim {

inline constexpr const char* kOrchestratorIdentity = "cosim_orchestrator";
inline constexpr const char* kSwapIdentity = "cosim_swap";

// The files of `identity` under `dir` (made absolute).
SecurityFiles security_files_for(const std::string& dir, const std::string& identity);
// "DIR/identities/NAME/identity.pem (the certificate of NAME)" for the first file of `files`
// that is not a readable regular file; nullopt when all are.
std::optional<std::string> missing_security_file(const SecurityFiles& files,
                                                 const std::string& identity);

}  // namespace cosim
