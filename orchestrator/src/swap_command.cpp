#include "cosim/orchestrator/swap_command.hpp"

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

#include "cosim/core/duration.hpp"
#include "cosim/core/protocol_topics.hpp"
#include "cosim/core/security_dir.hpp"
#include "cosim/orchestrator/live_run.hpp"

namespace cosim {

int run_swap_command(const SwapCommand& cmd) {
  LiveRun live;
  try {
    live = find_live_run(cmd.run, cmd.domain, cmd.dds, cmd.security_dir,
                         "schedule the swap with the scenario's swaps:");
  } catch (const LiveRunError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  const std::string& run_id = live.run_id;
  const std::uint32_t domain = live.domain;
  const Vendor vendor = live.vendor;
  const SimTimeNs step_ns = live.step_ns;
  if (cmd.to.empty()) {
    std::fprintf(stderr, "error: --to NAME is required\n");
    return 2;
  }
  SwapRequest rq;
  {
    std::random_device rd;
    char buf[32];
    std::snprintf(buf, sizeof(buf), "swap_%d_%08x", static_cast<int>(getpid()), rd());
    rq.request_id = buf;
  }
  rq.role = cmd.role;
  rq.to = cmd.to;
  rq.at_step = cmd.at_step;
  rq.strict = cmd.strict;
  if (!cmd.at_time.empty()) {
    try {
      rq.at_time_ns = parse_user_duration(cmd.at_time);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "error: --at-time: %s\n", e.what());
      return 2;
    }
  }

  TransportOptions topts;
  try {
    // A secured run: the swap tool's own identity, allowed to ask for swaps and nothing else.
    topts = live_run_transport_options(live, kSwapIdentity);
  } catch (const LiveRunError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  auto transport = make_transport(vendor, topts);
  std::mutex mu;
  std::condition_variable cv;
  std::optional<SwapReply> reply;
  auto reader = make_reader<SwapReply>(*transport, topics::kSwapReply, topics::swap_qos(),
                                       [&](const SwapReply& r) {
                                         std::lock_guard<std::mutex> lock(mu);
                                         if (r.request_id != rq.request_id) return;
                                         reply = r;
                                         cv.notify_all();
                                       });
  auto writer = make_writer<SwapRequest>(*transport, topics::kSwapRequest, topics::swap_qos());
  const auto t0 = std::chrono::steady_clock::now();
  const auto deadline = t0 + std::chrono::seconds(cmd.timeout_s);
  // The request is volatile: write it once the orchestrator's reader (and its reply writer)
  // are matched, so it is neither lost nor answered before we listen.
  while (writer.matched_readers() < 1 || reader.matched_writers() < 1) {
    if (std::chrono::steady_clock::now() >= deadline) {
      std::fprintf(stderr,
                   "error: no orchestrator of run '%s' on DDS domain %u (%s) answered within %d s "
                   "(is the run still going?)\n",
                   run_id.c_str(), domain, to_string(vendor), cmd.timeout_s);
      return 3;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (writer.matched_readers() > 1) {
    // Only one orchestrator drives a run id (a second one refuses to start), so this is
    // something else on the partition: do not let one request act on two runs.
    std::fprintf(stderr, "error: %d orchestrators listen for swaps of run '%s'; not asking any\n",
                 writer.matched_readers(), run_id.c_str());
    return 1;
  }
  const auto t_matched = std::chrono::steady_clock::now();
  writer.write(rq);
  std::unique_lock<std::mutex> lock(mu);
  if (!cv.wait_until(lock, deadline, [&] { return reply.has_value(); })) {
    std::fprintf(stderr, "error: the orchestrator of run '%s' did not answer within %d s\n",
                 run_id.c_str(), cmd.timeout_s);
    return 3;
  }
  const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
  const double answer_ms = ms(std::chrono::steady_clock::now() - t_matched);
  const double discovery_ms = ms(t_matched - t0);
  if (!reply->accepted) {
    std::printf("swap refused: %s\n", reply->detail.c_str());
    std::printf("answered %.1f ms after the request (DDS discovery took %.0f ms before it)\n",
                answer_ms, discovery_ms);
    return 1;
  }
  lock.unlock();
  SimTimeNs step = step_ns;
  if (step == 0) {
    // A run id, not its directory: the step length is in the configuration its orchestrator
    // publishes (transient-local, and the run is matched already).
    try {
      if (const auto c = wait_for_run_config(*transport, run_id, std::chrono::seconds(2)))
        step = c->config.step_ns;
    } catch (const std::exception&) {
      // Not readable as a scenario: the step without its time.
    }
  }
  const bool scheduled = reply->detail == kSwapScheduled;
  const std::string verb =
      scheduled ? "swap scheduled: " + cmd.to + " becomes" : "swap applied: " + cmd.to + " is";
  if (step > 0)
    std::printf("%s the active %s from step %lld (t = %s s)\n", verb.c_str(), cmd.role.c_str(),
                static_cast<long long>(reply->step),
                format_seconds(step_start(reply->step, step)).c_str());
  else
    std::printf("%s the active %s from step %lld\n", verb.c_str(), cmd.role.c_str(),
                static_cast<long long>(reply->step));
  std::printf("answered %.1f ms after the request (DDS discovery took %.0f ms before it)\n",
              answer_ms, discovery_ms);
  return 0;
}

}  // namespace cosim
