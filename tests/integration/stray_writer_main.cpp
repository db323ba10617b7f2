// cosim_stray_writer (a test tool): a process that is not in a run's roster but publishes CMG
// commands on the run's own partition and topic, as a rogue or misconfigured writer would. The
// run must ignore its samples and report it.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <thread>

#include "cosim/core/protocol_topics.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cosim_stray_writer: publishes CMG commands on a run's topic as a stranger"};
  std::string run_id, topic_owner = "controller", port = "command", as = "rogue";
  std::string dds = "cyclone";
  std::uint32_t domain = 0;
  long long steps = 1000;
  app.add_option("--run", run_id, "run id to intrude on")->required();
  app.add_option("--owner", topic_owner, "topic owner (participant or role)");
  app.add_option("--port", port, "output port");
  app.add_option("--as", as, "source name written into the sample headers");
  app.add_option("--dds", dds, "fast | cyclone");
  app.add_option("--domain", domain, "DDS domain");
  app.add_option("--steps", steps, "steps 0..N-1 to publish, every millisecond");
  CLI11_PARSE(app, argc, argv);
  cosim::TransportOptions topts;
  topts.partition = cosim::topics::partition(run_id);
  topts.domain = domain;
  auto t = cosim::make_transport(cosim::parse_vendor(dds), topts);
  auto w = cosim::make_writer<cosim::Stamped<cosim::CmgCommand>>(
      *t, cosim::topics::data(topic_owner, port), cosim::topics::data_qos());
  for (long long k = 0; k < steps; ++k) {
    cosim::CmgCommand c;
    c.u1 = c.u2 = 1.0;  // far outside the laws' bounds: a consumed sample would show at once
    c.u3 = 10.0;
    w.write(cosim::Stamped<cosim::CmgCommand>{cosim::SampleHeader{k, as, false}, c});
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::printf("published %lld samples as '%s' on %s\n", steps, as.c_str(),
              cosim::topics::data(topic_owner, port).c_str());
  return 0;
}
