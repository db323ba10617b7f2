#include "cosim/orchestrator/pki_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "cosim/core/security_dir.hpp"
#include "cosim/orchestrator/security_documents.hpp"
#include "cosim/orchestrator/shell_command.hpp"

namespace fs = std::filesystem;

namespace cosim {
namespace {

void openssl(const std::string& args) {
  const ShellResult r = run_shell("openssl " + args);
  if (r.exit_code != 0)
    throw std::runtime_error("openssl " + args.substr(0, args.find(' ')) + " failed (exit " +
                             std::to_string(r.exit_code) + "): " + r.output);
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

// xs:dateTime in UTC of now + `days` (negative: in the past).
std::string utc_date(int days) {
  const std::time_t t = std::time(nullptr) + static_cast<std::time_t>(days) * 86400;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

// An S/MIME signature by the CA, in the text form both vendors' plugins read.
void sign(const fs::path& ca, const fs::path& ca_key, const fs::path& in, const fs::path& out) {
  openssl("smime -sign -text -in " + shell_quoted(in.string()) + " -out " +
          shell_quoted(out.string()) + " -signer " + shell_quoted(ca.string()) + " -inkey " +
          shell_quoted(ca_key.string()));
}

// A prime256v1 key (ECDSA-SHA256 for PKI-DH), readable by its owner only.
void make_key(const fs::path& key) {
  openssl("genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out " +
          shell_quoted(key.string()));
  fs::permissions(key, fs::perms::owner_read | fs::perms::owner_write);
}

}  // namespace

int run_pki_init(const PkiRequest& rq) {
  Scenario sc;
  std::vector<IdentityGrants> grants;
  try {
    sc = load_scenario_file(rq.scenario_path, rq.overrides);
    grants = grants_of(sc);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  if (rq.days < 1) {
    std::fprintf(stderr, "error: --days must be >= 1\n");
    return 2;
  }
  const fs::path dir = fs::absolute(rq.dir).lexically_normal();
  // The paths every identity shares (the CA certificate, the governance document).
  const SecurityFiles layout = security_files_for(dir.string(), kOrchestratorIdentity);
  const fs::path ca = layout.identity_ca;
  const fs::path ca_key = dir / "ca" / "identity_ca_key.pem";
  try {
    fs::create_directories(dir / "ca");
    fs::create_directories(dir / "identities");
    const bool have_ca = fs::exists(ca) && fs::exists(ca_key);
    if (!have_ca) {
      make_key(ca_key);
      openssl("req -new -x509 -sha256 -key " + shell_quoted(ca_key.string()) + " -out " +
              shell_quoted(ca.string()) + " -days " + std::to_string(rq.days) + " -subj " +
              shell_quoted("/O=cosim/CN=cosim run CA " + sc.name));
    }
    std::printf("ca           %s (%s)\n", ca.c_str(), have_ca ? "kept" : "created");
    write_text(dir / "governance.xml", governance_xml());
    sign(ca, ca_key, dir / "governance.xml", layout.governance);
    std::printf("governance   %s (signed)\n", layout.governance.c_str());

    const std::string not_before = utc_date(-1), not_after = utc_date(rq.days);
    std::random_device rd;
    for (const auto& g : grants) {
      const SecurityFiles f = security_files_for(dir.string(), g.identity);
      const fs::path id_dir = fs::path(f.identity_certificate).parent_path();
      fs::create_directories(id_dir);
      const bool have = fs::exists(f.identity_certificate) && fs::exists(f.private_key);
      if (!have) {
        make_key(f.private_key);
        const fs::path csr = id_dir / "identity.csr";
        openssl("req -new -sha256 -key " + shell_quoted(f.private_key) + " -out " +
                shell_quoted(csr.string()) + " -subj " +
                shell_quoted(certificate_subject(g.identity)));
        char serial[24];
        std::snprintf(serial, sizeof(serial), "0x%08x%08x", rd(), rd());
        openssl("x509 -req -sha256 -in " + shell_quoted(csr.string()) + " -CA " +
                shell_quoted(ca.string()) + " -CAkey " + shell_quoted(ca_key.string()) +
                " -set_serial " + serial + " -days " + std::to_string(rq.days) + " -out " +
                shell_quoted(f.identity_certificate));
        fs::remove(csr);
      }
      const fs::path xml = id_dir / "permissions.xml";
      write_text(xml, permissions_xml(g, not_before, not_after));
      sign(ca, ca_key, xml, f.permissions);
      const auto topics = [](std::size_t n) {
        return std::to_string(n) + (n == 1 ? " topic" : " topics");
      };
      std::printf("identity     %-20s %s; may publish %s, subscribe %s\n", g.identity.c_str(),
                  have ? "kept" : "created", topics(g.publish.size()).c_str(),
                  topics(g.subscribe.size()).c_str());
    }
  } catch (const std::exception& e) {  // openssl failed, or a file could not be written
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  std::printf("secure a run with: cosim run %s --security %s\n", rq.scenario_path.c_str(),
              rq.dir.c_str());
  return 0;
}

}  // namespace cosim
