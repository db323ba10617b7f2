// cosim_stray_writer (a test tool): a process that is not in a run's roster but publishes CMG
// commands on the run's own partition and topic, as a rogue or misconfigured writer would. The
// run must ignore its samples and report it. With --security DIR --identity NAME it joins as
// that identity of a secured run (issue 14), e.g. the sensor trying to write the controller's
// command; without, it is a process with no identity on a secured run's domain.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "cosim/core/protocol_topics.hpp"
#include "cosim/core/security_dir.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cosim_stray_writer: publishes CMG commands on a run's topic as a stranger"};
  std::string run_id, topic_owner = "controller", port = "command", as = "rogue";
  std::string dds = "cyclone";
  std::uint32_t domain = 0;
  long long steps = 1000;
  std::string security_dir, identity;
  app.add_option("--run", run_id, "run id to intrude on")->required();
  app.add_option("--owner", topic_owner, "topic owner (participant or role)");
  app.add_option("--port", port, "output port");
  app.add_option("--as", as, "source name written into the sample headers");
  app.add_option("--dds", dds, "fast | cyclone");
  app.add_option("--domain", domain, "DDS domain");
  app.add_option("--steps", steps, "steps 0..N-1 to publish, every millisecond");
  app.add_option("--security", security_dir, "a secured run's `cosim pki` directory");
  app.add_option("--identity", identity, "the identity to use from it");
  CLI11_PARSE(app, argc, argv);
  cosim::TransportOptions topts;
  topts.partition = cosim::topics::partition(run_id);
  topts.domain = domain;
  if (!security_dir.empty()) topts.security = cosim::security_files_for(security_dir, identity);
  auto t = cosim::make_transport(cosim::parse_vendor(dds), topts);
  cosim::Writer<cosim::Stamped<cosim::CmgCommand>> w;
  try {
    w = cosim::make_writer<cosim::Stamped<cosim::CmgCommand>>(
        *t, cosim::topics::data(topic_owner, port), cosim::topics::data_qos());
  } catch (const std::exception& e) {
    // DDS-Security's access control refuses a writer the permissions do not grant.
    std::printf("refused: cannot write %s: %s\n", cosim::topics::data(topic_owner, port).c_str(),
                e.what());
    return 3;
  }
  int matched = 0;
  for (long long k = 0; k < steps; ++k) {
    cosim::CmgCommand c;
    c.u1 = c.u2 = 1.0;  // far outside the laws' bounds: a consumed sample would show at once
    c.u3 = 10.0;
    w.write(cosim::Stamped<cosim::CmgCommand>{cosim::SampleHeader{k, as, false}, c});
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    matched = std::max(matched, w.matched_readers());
  }
  std::printf("published %lld samples as '%s' on %s; matched readers: %d\n", steps, as.c_str(),
              cosim::topics::data(topic_owner, port).c_str(), matched);
  return 0;
}
