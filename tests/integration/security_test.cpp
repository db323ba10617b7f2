// Issue 14 through real processes: secured runs with DDS-Security (PKI-DH authentication,
// Permissions access control, AES-GCM-GMAC crypto, both vendors' builtin plugins), identities
// made by `cosim pki init` from the scenario. Every check reads the recorded CSVs, the manifest
// and the tools' own output.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <linux/if_ether.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cosim/core/csv_signal_file.hpp"
#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace cosim::testing;

namespace {

// The CMG initial-state case, 2 s: short enough for a handshake-heavy run on every vendor.
const std::vector<std::string> kShort = {"--set", "duration=2s"};

std::string make_pki(const std::string& name) {
  const std::string dir = scratch_dir(name);
  const auto r = run_cosim({"pki", "init", dir, "--scenario", scenario("cmg_initial_state")});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

std::string run_cmg(const std::string& name, std::vector<std::string> extra) {
  const std::string dir = scratch_dir(name);
  std::vector<std::string> args = {"run", scenario("cmg_initial_state"), "--out", dir, "--quiet"};
  args.insert(args.end(), kShort.begin(), kShort.end());
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cosim(args, 300);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_manifest(dir)["status"], "completed") << r.output;
  return dir;
}

void expect_same_recording(const std::string& a, const std::string& b) {
  for (const char* f : {"plant.state.csv", "sensor.measurement.csv", "controller.command.csv"})
    expect_same_file(a + "/" + f, b + "/" + f);
}

// Every frame seen on the loopback interface while it lives (a raw AF_PACKET socket: root or
// CAP_NET_RAW), appended to one buffer.
class LoopbackCapture {
 public:
  LoopbackCapture() {
    fd_ = socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (fd_ < 0) return;
    sockaddr_ll addr{};
    addr.sll_family = AF_PACKET;
    addr.sll_protocol = htons(ETH_P_ALL);
    addr.sll_ifindex = static_cast<int>(if_nametoindex("lo"));
    timeval tv{0, 100000};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    if (bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      close(fd_);
      fd_ = -1;
      return;
    }
    thread_ = std::thread([this] {
      std::vector<char> frame(70000);
      while (!stop_) {
        const ssize_t n = recv(fd_, frame.data(), frame.size(), 0);
        if (n > 0) bytes_.append(frame.data(), static_cast<std::size_t>(n));
      }
    });
  }
  ~LoopbackCapture() { stop(); }
  bool ok() const { return fd_ >= 0; }
  const std::string& stop() {
    if (thread_.joinable()) {
      stop_ = true;
      thread_.join();
    }
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
    return bytes_;
  }

 private:
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::string bytes_;
};

// How many of the recorded plant states' theta_x values (rows 1..100) appear in `bytes` as the
// 8 bytes of a little-endian double, as CDR puts them on the wire in plain text.
int plaintext_values_found(const std::string& run_dir, const std::string& bytes) {
  const auto state = cosim::read_csv_table(run_dir + "/plant.state.csv");
  const auto col = static_cast<std::size_t>(state.require_column("theta_x"));
  int found = 0;
  for (std::size_t i = 1; i <= 100 && i < state.rows.size(); ++i) {
    const double v = state.rows[i][col];
    const std::string pattern(reinterpret_cast<const char*>(&v), sizeof v);
    if (bytes.find(pattern) != std::string::npos) ++found;
  }
  return found;
}

}  // namespace

// `cosim pki init`: every identity, signed documents; a second run keeps what exists and adds
// a new participant's identity only.
TEST(Security, PkiInitMakesEveryIdentityAndKeepsThemOnARerun) {
  const std::string dir = scratch_dir("pki_rerun");
  auto r = run_cosim({"pki", "init", dir, "--scenario", scenario("cmg_initial_state")});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* id :
       {"cosim_orchestrator", "cosim_swap", "plant", "sensor", "controller", "recorder"}) {
    for (const char* f : {"identity.pem", "identity_key.pem", "permissions.p7s"})
      EXPECT_TRUE(fs::exists(dir + "/identities/" + id + "/" + f)) << id << "/" << f;
  }
  EXPECT_TRUE(fs::exists(dir + "/governance.p7s"));
  // The certificate is signed by the run's CA, with the identity's name as its subject.
  auto v = run_command("openssl verify -CAfile " + dir + "/ca/identity_ca.pem " + dir +
                       "/identities/sensor/identity.pem");
  EXPECT_EQ(v.exit_code, 0) << v.output;
  v = run_command("openssl x509 -noout -subject -nameopt RFC2253 -in " + dir +
                  "/identities/sensor/identity.pem");
  EXPECT_NE(v.output.find("CN=sensor,O=cosim"), std::string::npos) << v.output;
  const std::string before = read_file(dir + "/identities/sensor/identity.pem");
  r = run_cosim({"pki", "init", dir, "--scenario", scenario("cmg_swap")});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("sensor               kept"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("controller_b         created"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(dir + "/identities/sensor/identity.pem"), before);
}

class SecuredRun : public ::testing::TestWithParam<const char*> {};

// A secured run completes, and records the same bytes as the same run without security.
TEST_P(SecuredRun, RecordsTheSameBytesAsTheUnsecuredRun) {
  const std::string dds = GetParam();
  static const std::string pki = make_pki("pki_secured_run");
  const std::string plain = run_cmg(std::string("plain_") + dds, {"--dds", dds});
  const std::string secured =
      run_cmg(std::string("secured_") + dds, {"--dds", dds, "--security", pki});
  expect_same_recording(plain, secured);
}

INSTANTIATE_TEST_SUITE_P(Dds, SecuredRun, ::testing::Values("cyclone", "fast"));

// Without the files, a clear error naming the missing one, before anything starts.
TEST(Security, AMissingIdentityIsNamedBeforeAnythingStarts) {
  const std::string pki = make_pki("pki_missing");
  fs::remove(pki + "/identities/sensor/identity.pem");
  const std::string dir = scratch_dir("secured_missing");
  const auto r =
      run_cosim({"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--security", pki});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: security: cannot read " + pki +
                          "/identities/sensor/identity.pem (the certificate of sensor)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/plant.state.csv"));
}

// Strangers: a process with no identity, or with one from another CA, writing commands as
// `controller` on the run's own partition and topic (without security, the header's name is
// all the roster check has). Neither discovers the run: no reader ever matches its writer, and
// the plant's recording is byte-identical to the undisturbed run. An identity of the run
// (the sensor) writing the controller's command topic is refused by DDS.
TEST(Security, StrangersAreNotHeardAndAParticipantCannotWriteAnotherOnesTopic) {
  const std::string pki = make_pki("pki_strangers");
  const std::string other_ca = make_pki("pki_other_ca");
  const std::vector<std::string> paced = {"--security", pki, "--set", "duration=4s"};
  const std::string reference = run_cmg("strangers_reference", paced);
  const std::string dir = scratch_dir("strangers_secured");
  // Real time, so that the strangers write while the run goes on.
  const pid_t run = start_background(bin_dir() + "/cosim",
                                     {"run", scenario("cmg_initial_state"), "--out", dir, "--quiet",
                                      "--security", pki, "--set", "duration=4s", "--pace", "1"},
                                     dir + ".log");
  const std::string run_id = wait_for_run_id(dir);
  ASSERT_FALSE(run_id.empty()) << read_file(dir + ".log");
  const std::string stray = bin_dir() + "/cosim_stray_writer";
  const std::vector<std::string> as_controller = {"--run",      run_id,    "--as",
                                                  "controller", "--steps", "1500"};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), as_controller.begin(), as_controller.end());
    return extra;
  };
  const pid_t none = start_background(stray, with({}), dir + "_none.log");
  const pid_t foreign = start_background(
      stray, with({"--security", other_ca, "--identity", "controller"}), dir + "_foreign.log");
  const pid_t sensor = start_background(stray, with({"--security", pki, "--identity", "sensor"}),
                                        dir + "_sensor.log");
  EXPECT_EQ(wait_exit(none), 0) << read_file(dir + "_none.log");
  EXPECT_EQ(wait_exit(foreign), 0) << read_file(dir + "_foreign.log");
  EXPECT_EQ(wait_exit(sensor), 3) << read_file(dir + "_sensor.log");
  EXPECT_EQ(wait_exit(run), 0) << read_file(dir + ".log");
  for (const char* who : {"_none.log", "_foreign.log"}) {
    const std::string log = read_file(dir + who);
    EXPECT_NE(log.find("published 1500 samples as 'controller' on cosim/d/controller/command; "
                       "matched readers: 0"),
              std::string::npos)
        << who << ": " << log;
  }
  const std::string log = read_file(dir + "_sensor.log");
  EXPECT_NE(log.find("refused: cannot write cosim/d/controller/command"), std::string::npos) << log;
  EXPECT_EQ(read_manifest(dir)["status"], "completed");
  expect_same_recording(reference, dir);
}

// Packets on the wire are encrypted: a capture of the loopback during a secured Cyclone run
// (its data travels as UDP datagrams there) finds none of the plant's state values in plain
// text, where the same capture of the unsecured run finds them. The initial state is one no
// other run on this machine uses, so another run's traffic cannot match.
TEST(Security, TheWireCarriesNoPlaintextValueOfASecuredRun) {
  const std::string pki = make_pki("pki_wire");
  const std::vector<std::string> own = {"--dds", "cyclone", "--set",
                                        "plant.initial_state.theta_x=6.172839e-4"};
  std::vector<std::string> secured_args = own;
  secured_args.insert(secured_args.end(), {"--security", pki});
  LoopbackCapture plain_capture;
  if (!plain_capture.ok()) GTEST_SKIP() << "no raw socket on lo (needs root or CAP_NET_RAW)";
  const std::string plain = run_cmg("wire_plain", own);
  const int in_plain = plaintext_values_found(plain, plain_capture.stop());
  LoopbackCapture secured_capture;
  const std::string secured = run_cmg("wire_secured", secured_args);
  const std::string& bytes = secured_capture.stop();
  EXPECT_GE(in_plain, 50) << "the unsecured run's values should be on the wire in plain text";
  EXPECT_GT(bytes.size(), 100000u) << "the secured run's traffic was not captured";
  EXPECT_EQ(plaintext_values_found(secured, bytes), 0);
  expect_same_recording(plain, secured);
}

// Mixed vendors under security cannot join (see secured_mixed_vendors): refused before anything
// starts, by `cosim run --dds mixed` and by `cosim validate` when the scenario's own `dds:`
// keys mix them.
TEST(Security, AMixedVendorRunIsRefusedWithTheReason) {
  const std::string pki = make_pki("pki_mixed");
  const std::string dir = scratch_dir("secured_mixed");
  auto r = run_cosim({"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--dds",
                      "mixed", "--security", pki});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: security: a secured run needs one DDS vendor for all its "
                          "processes, and participant 'plant' is on cyclone while participant "
                          "'sensor' is on fast"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/plant.state.csv"));
  r = run_cosim({"validate", scenario("cmg_initial_state"), "--set", "security={dir: " + pki + "}",
                 "--set", "plant.dds=fast", "--set", "sensor.dds=cyclone"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("participant 'sensor' is on cyclone while participant 'plant' is on "
                          "fast"),
            std::string::npos)
      << r.output;
}

// `cosim swap` on a secured run: it finds the run's security directory in run.json and asks with
// its own identity (cosim_swap, which may publish swap requests and nothing else); the swap
// lands where asked.
TEST(Security, CosimSwapAsksASecuredRunWithItsOwnIdentity) {
  const std::string pki = scratch_dir("pki_swap");
  auto r = run_cosim({"pki", "init", pki, "--scenario", scenario("cmg_swap")});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string dir = scratch_dir("secured_swap");
  const pid_t run =
      start_background(bin_dir() + "/cosim",
                       {"run", scenario("cmg_swap"), "--out", dir, "--quiet", "--security", pki,
                        "--set", "swaps=[]", "--set", "duration=4s", "--pace", "1"},
                       dir + ".log");
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 50)) << read_file(dir + ".log");
  r = run_command(bin_dir() + "/cosim swap '" + dir +
                  "' --role controller --to controller_b --at-step 600");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(wait_exit(run), 0) << read_file(dir + ".log");
  const auto swaps = events_of_kind(read_manifest(dir), "swap");
  ASSERT_EQ(swaps.size(), 1u);
  EXPECT_EQ(swaps[0]["step"], 600);
  EXPECT_EQ(swaps[0]["mode"], "requested");
}
