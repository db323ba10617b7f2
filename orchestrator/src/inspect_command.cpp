#include "cosim/orchestrator/inspect_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "cosim/core/data_type_dispatch.hpp"
#include "cosim/core/duration.hpp"
#include "cosim/core/protocol_topics.hpp"
#include "cosim/core/service_catalog.hpp"
#include "cosim/orchestrator/live_run.hpp"

namespace cosim {
namespace {

const char* state_name(ParticipantState s) {
  switch (s) {
    case ParticipantState::joined:
      return "joined";
    case ParticipantState::ready:
      return "ready";
    case ParticipantState::finished:
      return "finished";
    case ParticipantState::failed:
      return "failed";
  }
  return "?";
}

// One output topic of the run, as seen from here: the samples of each writing instance.
struct SignalSeen {
  std::string signal;  // PARTICIPANT.PORT, or ROLE.PORT for a role with standbys
  TypeId type;
  std::int64_t samples = 0;  // part 0 of each sample (an event port's promises included)
  StepIndex last_step = -1;
};

// Everything inspect listens to, updated by the readers' callbacks under one mutex.
struct RunView {
  std::mutex mu;
  std::map<std::string, Announcement> announced;  // by participant name
  std::optional<Roster> roster;
  std::optional<Shutdown> shutdown;
  std::vector<SignalSeen> signals;
  StepIndex step = -1;  // the highest step of any active (unshadowed) sample
  // Samples count only from a step past this one (set when watching starts): the history a
  // transient-local topic replays to a new reader may still arrive then, with older steps.
  StepIndex counted_after = std::numeric_limits<StepIndex>::max();
};

struct Snapshot {
  std::vector<std::int64_t> samples;
  StepIndex step = -1;
  std::chrono::steady_clock::time_point at;
};

// `start`: from now on only samples of steps after the newest one seen so far count.
Snapshot snapshot(RunView& v, bool start = false) {
  std::lock_guard<std::mutex> lock(v.mu);
  if (start) v.counted_after = v.step;
  Snapshot s;
  for (const auto& sig : v.signals) s.samples.push_back(sig.samples);
  s.step = v.step;
  s.at = std::chrono::steady_clock::now();
  return s;
}

}  // namespace

int run_inspect_command(const InspectCommand& cmd) {
  SimTimeNs watch_ns = 0;
  try {
    watch_ns = parse_user_duration(cmd.watch);
    if (watch_ns <= 0) throw std::invalid_argument("must be longer than 0 s");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: --watch: %s\n", e.what());
    return 2;
  }
  int exit_code = 0;
  auto listener = listen_to_live_run(cmd.target, "it cannot be inspected", exit_code);
  if (!listener) return exit_code;
  const LiveRun& live = listener->run;
  Transport* transport = listener->transport.get();
  const Scenario& sc = listener->found.scenario;
  const RunConfig& config = listener->found.config;

  RunView view;
  std::vector<std::unique_ptr<RawReader>> readers;
  auto announcements = make_reader<Announcement>(
      *transport, topics::kAnnouncement, topics::announcement_qos(), [&](const Announcement& a) {
        std::lock_guard<std::mutex> lock(view.mu);
        view.announced[a.name] = a;
      });
  auto roster =
      make_reader<Roster>(*transport, topics::kRoster, topics::roster_qos(), [&](const Roster& r) {
        std::lock_guard<std::mutex> lock(view.mu);
        if (!view.roster || r.version >= view.roster->version) view.roster = r;
      });
  auto shutdown = make_reader<Shutdown>(*transport, topics::kShutdown, topics::shutdown_qos(),
                                        [&](const Shutdown& s) {
                                          std::lock_guard<std::mutex> lock(view.mu);
                                          view.shutdown = s;
                                        });
  // Every output topic once: the instances of a role share theirs (Scenario::topic_owner).
  std::vector<std::pair<std::string, std::string>> topics_seen;
  for (const auto& p : sc.participants) {
    const ServiceSpec* svc = find_service(p.service);
    if (!svc) continue;
    const std::string owner = sc.topic_owner(p.name);
    for (const auto& o : outputs_of(*svc, p.settings)) {
      if (std::find(topics_seen.begin(), topics_seen.end(), std::pair{owner, o.name}) !=
          topics_seen.end())
        continue;
      topics_seen.emplace_back(owner, o.name);
      view.signals.push_back({owner + "." + o.name, o.type});
    }
  }
  for (std::size_t i = 0; i < view.signals.size(); ++i) {
    const auto& [owner, port] = topics_seen[i];
    with_data_type(view.signals[i].type, [&](auto v) {
      using T = decltype(v);
      ReaderCallbacks cbs;
      cbs.on_sample = [&view, i](const void* p) {
        const auto& s = *static_cast<const Stamped<T>*>(p);
        if (s.header.part != 0) return;
        std::lock_guard<std::mutex> lock(view.mu);
        auto& sig = view.signals[i];
        if (s.header.step > view.counted_after) ++sig.samples;
        sig.last_step = std::max(sig.last_step, s.header.step);
        if (!s.header.shadow) view.step = std::max(view.step, s.header.step);
      };
      readers.push_back(transport->create_reader(TypeIdOf<Stamped<T>>::value,
                                                 topics::data(owner, port), topics::data_qos(),
                                                 std::move(cbs)));
    });
  }
  // Discovery first (and the history a transient-local topic replays to a new reader), so that
  // the rates count only what is published while we watch.
  const auto discovery_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (std::chrono::steady_clock::now() < discovery_deadline &&
         !std::all_of(readers.begin(), readers.end(),
                      [](const auto& r) { return r->matched_writers() > 0; }))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const Snapshot s0 = snapshot(view, true);
  std::this_thread::sleep_for(std::chrono::nanoseconds(watch_ns));
  const Snapshot s1 = snapshot(view);
  const double seconds = std::chrono::duration<double>(s1.at - s0.at).count();

  std::lock_guard<std::mutex> lock(view.mu);
  // The participants' own vendors (mixed when they differ), not the one we listen with.
  std::set<std::string> vendors;
  for (const auto& [name, a] : view.announced)
    if (!a.vendor.empty()) vendors.insert(a.vendor);
  const std::string run_vendor = vendors.empty()       ? to_string(live.vendor)
                                 : vendors.size() == 1 ? *vendors.begin()
                                                       : std::string("mixed");
  std::printf("run %s (%s, DDS domain %u): scenario %s, %lld steps of %s s\n", live.run_id.c_str(),
              run_vendor.c_str(), live.domain, sc.name.c_str(),
              static_cast<long long>(config.steps), format_seconds(config.step_ns).c_str());
  if (view.shutdown) {
    std::printf("%s at step %lld%s%s\n",
                view.shutdown->status == RunStatus::completed ? "ended: completed"
                : view.shutdown->status == RunStatus::draining
                    ? "aborting: completing the steps up to the failure, through"
                    : "ended: aborted",
                static_cast<long long>(view.shutdown->last_step),
                view.shutdown->reason.empty() ? "" : ": ", view.shutdown->reason.c_str());
  } else if (s1.step < 0) {
    std::printf("not stepping yet (no sample in %.1f s)\n", seconds);
  } else {
    std::printf("step %lld of %lld (t = %s s), %.0f steps/s over %.1f s\n",
                static_cast<long long>(s1.step), static_cast<long long>(config.steps),
                format_seconds(step_start(s1.step, config.step_ns)).c_str(),
                static_cast<double>(s1.step - std::max<StepIndex>(s0.step, 0)) / seconds, seconds);
  }
  std::printf("\nparticipants:\n  %-16s %-12s %-8s %-9s %-16s %-8s %-8s %s\n", "NAME", "ROLE",
              "ACTIVE", "STATE", "HOST", "VENDOR", "PID", "SERVICE");
  for (const auto& p : sc.participants) {
    std::string active = p.standby ? "standby" : "active";
    std::string state = "absent";
    if (view.roster) {
      for (const auto& e : view.roster->entries)
        if (e.name == p.name) {
          active = e.active ? "active" : (e.shadow ? "shadow" : "standby");
          if (!e.present) {
            state = "lost";
            active = "-";  // neither active nor a standby any more (a failover's old instance)
          }
        }
    }
    const auto a = view.announced.find(p.name);
    if (a != view.announced.end() && state != "lost") state = state_name(a->second.state);
    const bool seen = a != view.announced.end();
    std::printf("  %-16s %-12s %-8s %-9s %-16s %-8s %-8s %s\n", p.name.c_str(), p.role.c_str(),
                active.c_str(), state.c_str(), seen ? a->second.host.c_str() : "-",
                seen ? a->second.vendor.c_str() : "-",
                seen ? std::to_string(a->second.pid).c_str() : "-", p.service.c_str());
  }
  std::printf("\nsignals:\n  %-28s %-20s %10s %10s\n", "SIGNAL", "TYPE", "SAMPLES/S", "LAST STEP");
  for (std::size_t i = 0; i < view.signals.size(); ++i) {
    const auto& sig = view.signals[i];
    std::printf("  %-28s %-20s %10.0f %10lld\n", sig.signal.c_str(), type_name(sig.type),
                static_cast<double>(s1.samples[i] - s0.samples[i]) / seconds,
                static_cast<long long>(sig.last_step));
  }
  return 0;
}

}  // namespace cosim
