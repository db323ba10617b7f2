#pragma once
// `cosim pki init DIR --scenario SCENARIO.yaml` (issue 14): the identities and documents of a
// secured run, in the layout of cosim/core/security_dir.hpp. openssl (the command line tool)
// makes the keys, certificates and S/MIME signatures; what is granted comes from the
// scenario's wiring (security_documents.hpp).
//
// Re-running it keeps the CA and every identity that exists (keys and certificates are never
// rewritten), adds the identities of new participants, and rewrites and re-signs the
// governance and every permissions document with the same CA, so nothing issued before is
// invalidated.
#include <string>
#include <vector>

#include "cosim/core/scenario.hpp"

namespace cosim {

struct PkiRequest {
  std::string dir;
  std::string scenario_path;
  std::vector<Override> overrides;
  int days = 3650;  // validity of the CA, the certificates and the permissions
};

// Prints one line per identity; 0 on success, 2 on bad input, 1 when openssl fails (its
// message is printed).
int run_pki_init(const PkiRequest& request);

}  // namespace cosim
