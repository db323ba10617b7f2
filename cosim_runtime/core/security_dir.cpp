#include "cosim/core/security_dir.hpp"

#include <filesystem>
#include <fstream>
#include <utility>

namespace fs = std::filesystem;

namespace cosim {

SecurityFiles security_files_for(const std::string& dir, const std::string& identity) {
  const fs::path d = fs::absolute(dir).lexically_normal();
  const fs::path id = d / "identities" / identity;
  SecurityFiles f;
  f.identity_ca = (d / "ca" / "identity_ca.pem").string();
  f.permissions_ca = f.identity_ca;  // one CA signs identities and documents
  f.governance = (d / "governance.p7s").string();
  f.identity_certificate = (id / "identity.pem").string();
  f.private_key = (id / "identity_key.pem").string();
  f.permissions = (id / "permissions.p7s").string();
  return f;
}

std::optional<std::string> missing_security_file(const SecurityFiles& f,
                                                 const std::string& identity) {
  const std::pair<const std::string*, std::string> files[] = {
      {&f.identity_ca, "the run's CA certificate"},
      {&f.governance, "the signed governance document"},
      {&f.identity_certificate, "the certificate of " + identity},
      {&f.private_key, "the private key of " + identity},
      {&f.permissions, "the signed permissions of " + identity}};
  for (const auto& [path, what] : files) {
    std::error_code ec;
    if (!fs::is_regular_file(*path, ec) || !std::ifstream(*path).good())
      return *path + " (" + what + ")";
  }
  return std::nullopt;
}

}  // namespace cosim
