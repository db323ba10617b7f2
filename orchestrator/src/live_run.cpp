#include "cosim/orchestrator/live_run.hpp"

#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "cosim/core/protocol_topics.hpp"
#include "cosim/core/run_config_scenario.hpp"
#include "cosim/core/run_id.hpp"
#include "cosim/core/scenario.hpp"
#include "cosim/core/security_dir.hpp"
#include "cosim/orchestrator/dds_host_config.hpp"

namespace fs = std::filesystem;

namespace cosim {

LiveRun find_live_run(const std::string& run, std::uint32_t domain, const std::string& dds,
                      const std::string& security_dir, const std::string& what_instead) {
  LiveRun r;
  r.run_id = run;
  r.domain = domain;
  r.vendor = parse_vendor(dds);
  r.security_dir = security_dir;
  if (fs::is_directory(run)) {
    r.run_dir = run;
    const fs::path live = fs::path(run) / "run.json";
    std::ifstream in(live);
    if (!in) throw LiveRunError(run + " has no run.json: is it the directory of a cosim run?");
    try {
      const auto j = nlohmann::json::parse(in);
      r.run_id = j.at("run_id").get<std::string>();
      r.domain = j.at("domain").get<std::uint32_t>();
      r.vendor = parse_vendor(j.at("dds").get<std::string>());
      r.step_ns = j.value("step_ns", SimTimeNs{0});
      if (r.security_dir.empty()) r.security_dir = j.value("security_dir", std::string());
    } catch (const std::exception& e) {
      throw LiveRunError(live.string() + ": " + e.what());
    }
    // A run on several hosts: from one of its hosts, that host's DDS files (RUN_DIR/dds/HOST,
    // written by cosim run), so that discovery reaches the others by unicast.
    if (fs::exists(fs::path(run) / "dds")) {
      try {
        const Scenario sc = load_scenario_file((fs::path(run) / "scenario.yaml").string());
        if (const auto host = local_host_of(sc))
          r.dds_config_file =
              (fs::path(run) / "dds" / *host /
               (r.vendor == Vendor::cyclone ? "cyclonedds.xml" : "fastdds_profiles.xml"))
                  .string();
      } catch (const std::exception&) {
        // Not a multi-host run after all: the default configuration.
      }
    }
  }
  if (r.vendor == Vendor::inproc)
    // Its participants and orchestrator are threads of one process: no other process reaches
    // them.
    throw LiveRunError(run + " is an in-process run (cosim run --inproc): it cannot be reached " +
                       "from another process; " + what_instead);
  if (!r.run_dir.empty()) {
    // The manifest is written once, when the run is over: nobody is left to answer.
    std::ifstream manifest(fs::path(run) / "manifest.json");
    if (manifest) {
      std::string status = "ended";
      try {
        status = nlohmann::json::parse(manifest).value("status", status);
      } catch (const std::exception&) {
        // Unreadable: still a finished run.
      }
      throw LiveRunError(run + ": the run is over (" + status + ", manifest.json written)");
    }
  }
  if (r.run_id == run && run.find('/') != std::string::npos)
    throw LiveRunError(run + ": no such run directory");
  // A run id is a DDS partition, where `*` would match every run: reach exactly one.
  if (const auto why = run_id_problem(r.run_id)) throw LiveRunError(*why);
  return r;
}

TransportOptions live_run_transport_options(const LiveRun& run, const std::string& identity) {
  TransportOptions topts;
  topts.partition = topics::partition(run.run_id);
  topts.domain = run.domain;
  topts.config_file = run.dds_config_file;
  if (!run.security_dir.empty()) {
    topts.security = security_files_for(run.security_dir, identity);
    if (const auto missing = missing_security_file(topts.security, identity))
      throw LiveRunError("security: cannot read " + *missing);
  }
  return topts;
}

std::optional<LiveRunConfig> wait_for_run_config(Transport& transport, const std::string& run_id,
                                                 std::chrono::milliseconds timeout) {
  std::mutex mu;
  std::condition_variable cv;
  std::optional<RunConfig> got;
  auto reader = make_reader<RunConfig>(transport, topics::kRunConfig, topics::config_qos(),
                                       [&](const RunConfig& c) {
                                         std::lock_guard<std::mutex> lock(mu);
                                         if (got || c.run_id != run_id) return;
                                         got = c;
                                         cv.notify_all();
                                       });
  std::unique_lock<std::mutex> lock(mu);
  if (!cv.wait_for(lock, timeout, [&] { return got.has_value(); })) return std::nullopt;
  const RunConfig config = *got;
  lock.unlock();
  reader = {};  // no callback into this frame once it returns
  return LiveRunConfig{config, scenario_of(config)};
}

std::optional<LiveRunListener> listen_to_live_run(const LiveRunArgs& target,
                                                  const std::string& what, int& exit_code) {
  LiveRunListener l;
  try {
    l.run = find_live_run(target.run, target.domain, target.dds, "",
                          "use its own terminal and recording instead");
    if (!l.run.security_dir.empty())
      throw LiveRunError(
          "the run is secured (DDS-Security): no identity of its `cosim pki` directory may read "
          "every topic, so " +
          what);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    exit_code = 2;
    return std::nullopt;
  }
  l.transport = make_transport(l.run.vendor, live_run_transport_options(l.run, ""));
  auto found =
      wait_for_run_config(*l.transport, l.run.run_id, std::chrono::seconds(target.timeout_s));
  if (!found) {
    std::fprintf(stderr, "error: no run '%s' on DDS domain %u (%s) answered within %d s\n",
                 l.run.run_id.c_str(), l.run.domain, to_string(l.run.vendor), target.timeout_s);
    exit_code = 3;
    return std::nullopt;
  }
  l.found = std::move(*found);
  return l;
}

}  // namespace cosim
