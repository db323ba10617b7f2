#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>

#include "cosim/core/csv_signal_file.hpp"
#include "cosim/core/data_type_dispatch.hpp"
#include "cosim/core/duration.hpp"
#include "cosim/core/protocol_topics.hpp"
#include "cosim/core/record_fields.hpp"
#include "cosim/core/service_catalog.hpp"
#include "cosim/orchestrator/inspect_command.hpp"
#include "cosim/orchestrator/live_run.hpp"

namespace cosim {
namespace {

constexpr std::chrono::seconds kMatchTimeout{30};

}  // namespace

int run_echo_command(const EchoCommand& cmd) {
  SimTimeNs for_ns = 0;
  try {
    if (!cmd.duration.empty()) for_ns = parse_user_duration(cmd.duration);
    if (!cmd.duration.empty() && for_ns <= 0)
      throw std::invalid_argument("must be longer than 0 s");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: --for: %s\n", e.what());
    return 2;
  }
  const auto dot = cmd.signal.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == cmd.signal.size()) {
    std::fprintf(stderr, "error: SIGNAL must be PARTICIPANT.PORT, got '%s'\n", cmd.signal.c_str());
    return 2;
  }
  const std::string source = cmd.signal.substr(0, dot);
  const std::string port = cmd.signal.substr(dot + 1);

  int exit_code = 0;
  auto listener = listen_to_live_run(cmd.target, "its samples cannot be echoed", exit_code);
  if (!listener) return exit_code;
  const LiveRun& live = listener->run;
  Transport* transport = listener->transport.get();
  const LiveRunConfig* found = &listener->found;
  const Scenario& sc = found->scenario;
  const ParticipantSpec* p = sc.find(source);
  const ServiceSpec* svc = p ? find_service(p->service) : nullptr;
  std::optional<TypeId> type;
  std::string ports;
  if (svc)
    for (const auto& o : outputs_of(*svc, p->settings)) {
      if (o.name == port) type = o.type;
      ports += (ports.empty() ? "" : ", ") + source + "." + o.name;
    }
  if (!type) {
    if (!p)
      std::fprintf(stderr, "error: run %s (scenario %s) has no participant '%s'\n",
                   live.run_id.c_str(), sc.name.c_str(), source.c_str());
    else
      std::fprintf(stderr, "error: participant '%s' has no output '%s' (outputs: %s)\n",
                   source.c_str(), port.c_str(), ports.empty() ? "none" : ports.c_str());
    return 2;
  }

  // Rows go out as they come: line-buffered even into a pipe.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::mutex mu;
  std::condition_variable cv;
  long long rows = 0;
  bool ended = false;
  std::string ended_how;
  auto shutdown = make_reader<Shutdown>(
      *transport, topics::kShutdown, topics::shutdown_qos(), [&](const Shutdown& s) {
        if (s.status == RunStatus::draining) return;  // the final one follows
        std::lock_guard<std::mutex> lock(mu);
        ended = true;
        ended_how = (s.status == RunStatus::completed ? "completed" : "aborted") +
                    std::string(" at step ") + std::to_string(s.last_step);
        cv.notify_all();
      });
  std::unique_ptr<RawReader> reader;
  with_data_type(*type, [&](auto v) {
    using T = decltype(v);
    if (!cmd.no_header) {
      std::string header = "step,t";
      for (const auto& f : RecordFields<T>::names()) header += "," + f;
      std::printf("%s\n", header.c_str());
    }
    ReaderCallbacks cbs;
    // The samples of this instance only (the instances of a role share the topic), part 0 (the
    // value at t_k), values only (an event port's promises carry none): the recorder's rows.
    cbs.on_sample = [&, source](const void* raw) {
      const auto& s = *static_cast<const Stamped<T>*>(raw);
      if (s.header.source != source || s.header.part != 0 || s.header.promise_only) return;
      std::string row;
      append_csv_row(row, s.header.step, step_start(s.header.step, found->config.step_ns),
                     RecordFields<T>::values(s.value));
      std::lock_guard<std::mutex> lock(mu);
      if (cmd.count >= 0 && rows >= cmd.count) return;
      std::fwrite(row.data(), 1, row.size(), stdout);
      ++rows;
      if (cmd.count >= 0 && rows >= cmd.count) cv.notify_all();
    };
    reader = transport->create_reader(TypeIdOf<Stamped<T>>::value,
                                      topics::data(sc.topic_owner(source), port),
                                      topics::data_qos(), std::move(cbs));
  });
  {
    std::unique_lock<std::mutex> lock(mu);
    auto done = [&] { return ended || (cmd.count >= 0 && rows >= cmd.count); };
    if (for_ns > 0) {
      // `--for` counts from when the signal's writer is matched: discovering a run can take
      // seconds on a loaded machine (a Fast DDS participant whose first announcements were
      // missed waits for the next round), and that is no time of the signal's.
      const auto give_up = std::chrono::steady_clock::now() + kMatchTimeout;
      while (!done() && reader->matched_writers() < 1 && std::chrono::steady_clock::now() < give_up)
        cv.wait_for(lock, std::chrono::milliseconds(10), done);
      if (!done() && reader->matched_writers() < 1) {
        std::fprintf(stderr, "error: no writer of %s in run %s within %lld s\n", cmd.signal.c_str(),
                     live.run_id.c_str(), static_cast<long long>(kMatchTimeout.count()));
        return 3;
      }
      cv.wait_for(lock, std::chrono::nanoseconds(for_ns), done);
    } else {
      cv.wait(lock, done);
    }
  }
  reader.reset();
  std::fflush(stdout);
  std::lock_guard<std::mutex> lock(mu);
  if (ended) std::fprintf(stderr, "run %s %s\n", live.run_id.c_str(), ended_how.c_str());
  return 0;
}

}  // namespace cosim
