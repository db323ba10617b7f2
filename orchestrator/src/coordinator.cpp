#include "cosim/orchestrator/coordinator.hpp"

#include <unistd.h>

#include <algorithm>

#include "cosim/core/signal_flag.hpp"
#include "cosim/core/state_blob.hpp"

namespace cosim {
namespace {

// At most this many liveliness events per participant go into the manifest (a loaded machine
// with a short lease lapses often; the count of the rest is told in one more event).
constexpr int kLivelinessEventsKept = 10;

LivenessJudge::Options judge_options(const CoordinatorOptions& o) {
  LivenessJudge::Options j;
  j.lease = o.lease;
  // Frozen for longer than the lease is a loss: the bound for naming a frozen process.
  j.stop_limit = o.lease;
  // A participant on another host cannot be probed: five leases of silence (at least 2 s, a
  // loaded host's scheduling hiccup) after a lapse make the verdict.
  j.confirm_window = std::max(std::chrono::milliseconds(2000), 5 * o.lease);
  // Participants heartbeat every half lease while they step (ParticipantRuntime::run).
  j.silence_is_lapse = true;
  return j;
}

}  // namespace

Coordinator::Coordinator(Vendor vendor, const RunConfig& config, std::uint32_t domain,
                         std::vector<ExpectedParticipant> expected, CoordinatorOptions options)
    : config_(config),
      expected_(std::move(expected)),
      options_(std::move(options)),
      judge_(expected_.size(), judge_options(options_)) {
  const std::size_t n = expected_.size();
  launched_pid_.assign(n, 0);
  remote_.assign(n, 0);
  liveliness_events_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) index_[expected_[i].name] = i;
  done_flags_.assign(n, 0);
  state_.assign(n, "");
  handover_.assign(n, Handover{});
  ever_alive_.assign(n, 0);
  for (const auto& s : options_.swaps)
    swaps_.push_back(PendingSwap{s.at_step, s.role, s.to, s.strict, "scheduled", ""});
  roster_.version = 1;
  for (const auto& e : expected_)
    roster_.entries.push_back(RosterEntry{e.name, e.role, !e.standby, e.standby && e.shadow, true});

  TransportOptions topts;
  topts.partition = topics::partition(config.run_id);
  topts.domain = domain;
  transport_ = make_transport(vendor, topts);
  if (options_.run_id_check.count() > 0) refuse_if_run_id_in_use(options_.run_id_check);
  {
    Announcement self;
    self.run_id = config.run_id;
    self.name = "orchestrator";
    self.service = "cosim";
    self.pid = static_cast<std::int32_t>(getpid());
    char host[256] = {0};
    self.host = gethostname(host, sizeof(host) - 1) == 0 ? host : "unknown";
    self.vendor = to_string(vendor);
    orchestrator_writer_ =
        make_writer<Announcement>(*transport_, topics::kOrchestrator, topics::orchestrator_qos());
    orchestrator_writer_.write(self);
    // Our liveliness, with the scenario's lease like the participants' (participants confirm a
    // lapse with a probe of this pid before they believe it, so a short lease is safe).
    orchestrator_alive_writer_ = make_writer<Announcement>(
        *transport_, topics::kOrchestratorAlive,
        topics::alive_qos(
            std::chrono::duration_cast<std::chrono::nanoseconds>(options_.lease).count()));
    orchestrator_alive_writer_.write(self);
    self_ = self;
  }
  admission_writer_ =
      make_writer<Announcement>(*transport_, topics::kAdmission, topics::admission_qos());
  config_writer_ = make_writer<RunConfig>(*transport_, topics::kRunConfig, topics::config_qos());
  roster_writer_ = make_writer<Roster>(*transport_, topics::kRoster, topics::roster_qos());
  for (const auto& e : expected_)
    grant_writers_.push_back(
        make_writer<StepGrant>(*transport_, topics::grant(e.name), topics::grant_qos()));
  shutdown_writer_ = make_writer<Shutdown>(*transport_, topics::kShutdown, topics::shutdown_qos());
  swap_reply_writer_ = make_writer<SwapReply>(*transport_, topics::kSwapReply, topics::swap_qos());
  announce_reader_ =
      make_reader<Announcement>(*transport_, topics::kAnnouncement, topics::announcement_qos(),
                                [this](const Announcement& a) { on_announcement(a); });
  done_reader_ = make_reader<StepDone>(*transport_, topics::kDone, topics::done_qos(),
                                       [this](const StepDone& d) { on_done(d); });
  event_reader_ = make_reader<ParticipantEvent>(
      *transport_, topics::kEvent, topics::event_qos(), [this](const ParticipantEvent& e) {
        std::lock_guard<std::mutex> lock(mu_);
        auto it = index_.find(e.name);
        if (it == index_.end()) return;  // roster members only
        events_.push_back(e);
        judge_.on_sample(it->second, std::chrono::steady_clock::now());
      });
  swap_reader_ = make_reader<SwapRequest>(*transport_, topics::kSwapRequest, topics::swap_qos(),
                                          [this](const SwapRequest& r) { on_swap_request(r); });
  const TopicQos alive_qos = topics::alive_qos(
      std::chrono::duration_cast<std::chrono::nanoseconds>(options_.lease).count());
  for (std::size_t i = 0; i < n; ++i)
    alive_readers_.push_back(make_reader<Announcement>(
        *transport_, topics::alive(expected_[i].name), alive_qos,
        [this, i](const Announcement&) {
          // Its heartbeat (see ParticipantRuntime::run): proof of life after a lapse.
          std::lock_guard<std::mutex> lock(mu_);
          judge_.on_sample(i, std::chrono::steady_clock::now());
        },
        [this, i](int alive) {
          // A hint only: the judge confirms it (probe or silence) in drive() before anyone is
          // declared lost. Before stepping, a participant that dies is reported by the launcher
          // (with its exit code and log) or by the join timeout.
          std::unique_lock<std::mutex> lock(mu_);
          const auto now = std::chrono::steady_clock::now();
          if (alive > 0) {
            ever_alive_[i] = 1;
            judge_.on_regain(i, now);
            return;
          }
          if (!ever_alive_[i]) return;
          ever_alive_[i] = 0;
          judge_.on_lapse(i, now);
          cv_.notify_all();
        }));
  config_writer_.write(config_);
  roster_writer_.write(roster_);
}

Coordinator::~Coordinator() {
  alive_readers_.clear();
  swap_reader_ = {};
  event_reader_ = {};
  done_reader_ = {};
  announce_reader_ = {};
}

// Listens, before this orchestrator publishes anything, for another one on the run id's
// partition: its announcement (or, from an orchestrator that has not announced yet, its
// RunConfig) is transient-local, so a live one's reaches us once discovery has matched us.
// DDS cannot say "nobody is there", so the negative answer takes the whole `listen` time.
void Coordinator::refuse_if_run_id_in_use(std::chrono::milliseconds listen) {
  std::mutex mu;
  std::condition_variable cv;
  std::optional<Announcement> other;
  bool configured = false;
  auto announced = make_reader<Announcement>(
      *transport_, topics::kOrchestrator, topics::orchestrator_qos(), [&](const Announcement& a) {
        std::lock_guard<std::mutex> lock(mu);
        if (!other) other = a;
        cv.notify_all();
      });
  auto config = make_reader<RunConfig>(*transport_, topics::kRunConfig, topics::config_qos(),
                                       [&](const RunConfig&) {
                                         std::lock_guard<std::mutex> lock(mu);
                                         configured = true;
                                         cv.notify_all();
                                       });
  {
    std::unique_lock<std::mutex> lock(mu);
    cv.wait_for(lock, listen, [&] { return other.has_value(); });
  }
  // Not under `mu`: the vendor holds its reader's lock while it calls the callbacks above.
  const bool config_writer = config.matched_writers() > 0;
  // The readers go before the state their callbacks use.
  announced = {};
  config = {};
  const std::string in_use =
      "run id '" + config_.run_id + "' is already in use by a live orchestrator";
  if (other)
    throw RunIdInUse(in_use + " (pid " + std::to_string(other->pid) + " on host " + other->host +
                     ", " + other->vendor + ")");
  if (configured || config_writer)
    throw RunIdInUse(in_use + " (its pid and host unknown: it did not announce itself)");
}

void Coordinator::event_locked(nlohmann::json e) { run_events_.push_back(std::move(e)); }

void Coordinator::set_launched(const std::string& name, int pid) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = index_.find(name);
  if (it == index_.end()) return;
  launched_pid_[it->second] = pid;
  judge_.set_exit_watched(it->second, true);
}

void Coordinator::fail_locked(std::size_t i, const std::string& abort) {
  if (abort.empty() || !failure_.empty() || finished_) return;
  failure_ = abort;
  failed_participant_ = expected_[i].name;
  cv_.notify_all();
}

void Coordinator::set_remote(const std::string& name) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = index_.find(name);
  if (it != index_.end()) remote_[it->second] = 1;
}

std::optional<ProcessProbe> Coordinator::probe_locked(std::size_t i) const {
  if (remote_[i]) return std::nullopt;
  pid_t pid = 0;
  auto it = announcements_.find(expected_[i].name);
  if (it != announcements_.end()) {
    if (it->second.host != this_host_name()) return std::nullopt;  // not ours to look at
    pid = it->second.pid;
  } else {
    pid = launched_pid_[i];
  }
  if (pid <= 0) return std::nullopt;
  // Every participant carries the run id on its command line (--run ID): a pid that no longer
  // does was reused by someone else after ours exited.
  return probe_process(pid, config_.run_id);
}

void Coordinator::judge_locked(std::chrono::steady_clock::time_point now) {
  const auto findings = judge_.tick(now, [this](std::size_t i) -> std::optional<ProcessProbe> {
    if (!roster_.entries[i].present) return std::nullopt;
    return probe_locked(i);
  });
  for (const auto& f : findings) {
    const std::size_t i = f.who;
    if (f.kind == LivenessJudge::Kind::lost) {
      fail_locked(i, lost_locked(i, f.detail));
      continue;
    }
    const int n = ++liveliness_events_[i];
    if (n > kLivelinessEventsKept) continue;  // counted, told at the end of drive()
    event_locked({{"step", std::max<StepIndex>(current_, 0)},
                  {"kind", f.kind == LivenessJudge::Kind::lapsed ? "liveliness_lapsed"
                                                                 : "liveliness_regained"},
                  {"participant", expected_[i].name},
                  {"detail", describe_locked(i) + ": " + f.detail}});
  }
}

bool Coordinator::admit_locked(std::size_t i, const Announcement& a) {
  const std::string key = a.name + " " + std::to_string(a.pid) + " " + a.host;
  auto answered = answered_.find(key);
  if (answered != answered_.end()) return answered->second;
  auto holder = announcements_.find(a.name);
  const bool is_holder = holder != announcements_.end() && holder->second.pid == a.pid &&
                         holder->second.host == a.host;
  const bool is_launched = launched_pid_[i] == a.pid && a.host == this_host_name();
  // The name is taken while its participant is in the run: by the process that announced it
  // first, or by the one we launched under it. A replacement after a loss (`present` false:
  // failover or pause) takes the name over.
  bool taken = false;
  std::string held_by;
  if (roster_.entries[i].present) {
    if (holder != announcements_.end() && !is_holder) {
      taken = true;
      held_by = "pid " + std::to_string(holder->second.pid) + " on host " + holder->second.host;
    } else if (holder == announcements_.end() && launched_pid_[i] > 0 && !is_launched) {
      taken = true;
      held_by = "pid " + std::to_string(launched_pid_[i]) + " on host " + this_host_name() +
                " (launched by this orchestrator)";
    }
  }
  Announcement answer = a;
  answer.run_id = config_.run_id;
  answer.state = taken ? ParticipantState::failed : ParticipantState::ready;
  answer.detail =
      taken ? "the name '" + a.name + "' in run '" + config_.run_id + "' is held by " + held_by
            : "";
  admission_writer_.write(answer);
  answered_[key] = !taken;
  if (taken)
    event_locked({{"step", std::max<StepIndex>(current_, 0)},
                  {"kind", "name_taken"},
                  {"participant", a.name},
                  {"detail", "refused pid " + std::to_string(a.pid) + " on host " + a.host + ": " +
                                 answer.detail.substr(0, 900)}});
  return !taken;
}

std::string Coordinator::describe_locked(std::size_t i) const {
  std::string s = "'" + expected_[i].name + "'";
  auto it = announcements_.find(expected_[i].name);
  if (it != announcements_.end())
    s += " (pid " + std::to_string(it->second.pid) + ", host " + it->second.host + ")";
  return s;
}

void Coordinator::on_announcement(const Announcement& a) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = index_.find(a.name);
  if (it == index_.end()) {
    // A process on our partition that is not in the roster: reported, never used.
    if (std::find(strays_.begin(), strays_.end(), a.name) == strays_.end())
      strays_.push_back(a.name);
    return;
  }
  const std::size_t i = it->second;
  if (!admit_locked(i, a)) return;  // an intruder under a name in use: never used
  judge_.on_sample(i, std::chrono::steady_clock::now());
  // A replacement joining a paused run under the lost participant's name.
  if (!roster_.entries[i].present && paused_for_ == a.name && a.state == ParticipantState::ready) {
    announcements_[a.name] = a;
    roster_.entries[i].present = true;
    paused_for_.clear();
    publish_roster_locked(current_);
    handover_[i] = Handover{current_, a.name, state_[i]};
    event_locked({{"step", current_},
                  {"kind", "resumed"},
                  {"participant", a.name},
                  {"detail", "replacement " + describe_locked(i) + " joined; step " +
                                 std::to_string(current_) + " granted again"}});
    done_flags_[i] = 0;
    grant_locked(current_, true);
    cv_.notify_all();
    return;
  }
  if (!roster_.entries[i].present) return;  // a lost participant's late announcements
  announcements_[a.name] = a;
  if (a.state == ParticipantState::failed && failure_.empty()) {
    failure_ = "participant '" + a.name + "' failed: " + a.detail;
    failed_participant_ = a.name;
  }
  cv_.notify_all();
}

std::optional<std::string> Coordinator::wait_ready(
    std::chrono::milliseconds timeout, const std::function<std::string()>& abort_check) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock<std::mutex> lock(mu_);
  while (true) {
    if (!failure_.empty()) return failure_;
    std::vector<std::string> missing;
    for (const auto& e : expected_) {
      auto it = announcements_.find(e.name);
      if (it == announcements_.end() || it->second.state != ParticipantState::ready)
        missing.push_back(e.name);
    }
    if (missing.empty()) return std::nullopt;
    lock.unlock();
    std::string abort = abort_check ? abort_check() : "";
    lock.lock();
    if (!abort.empty()) return abort;
    if (std::chrono::steady_clock::now() >= deadline) {
      std::string names;
      for (const auto& m : missing) {
        auto it = announcements_.find(m);
        names += (names.empty() ? "" : ", ") + m +
                 (it == announcements_.end() ? " (never joined)" : " (joined, not ready)");
      }
      return "participants not ready within " + std::to_string(timeout.count() / 1000) +
             " s: " + names;
    }
    cv_.wait_for(lock, std::chrono::milliseconds(50));
  }
}

void Coordinator::publish_roster_locked(StepIndex effective_step) {
  ++roster_.version;
  roster_.effective_step = std::max<StepIndex>(effective_step, 0);
  roster_writer_.write(roster_);
}

void Coordinator::grant_locked(StepIndex k, bool to_all) {
  StepGrant g;
  g.step = k;
  g.t_ns = step_start(k, config_.step_ns);
  g.roster_version = roster_.version;
  for (std::size_t i = 0; i < expected_.size(); ++i) {
    if (!roster_.entries[i].present) continue;
    if (!to_all && !expected_[i].needs_grant) continue;
    if (handover_[i].step == k) {
      StepGrant h = g;
      h.handover_from = handover_[i].from;
      h.handover = handover_[i].blob;
      grant_writers_[i].write(h);
    } else {
      grant_writers_[i].write(g);
    }
  }
}

std::optional<std::size_t> Coordinator::active_of_locked(const std::string& role) const {
  for (std::size_t i = 0; i < expected_.size(); ++i)
    if (roster_.entries[i].role == role && roster_.entries[i].active) return i;
  return std::nullopt;
}

std::string Coordinator::check_swap_locked(const PendingSwap& s) const {
  auto to = index_.find(s.to);
  if (to == index_.end()) return "'" + s.to + "' is not a participant of this run";
  const RosterEntry& t = roster_.entries[to->second];
  if (t.role != s.role) return "'" + s.to + "' is not an instance of role '" + s.role + "'";
  if (!t.present) return "'" + s.to + "' is not present (lost)";
  if (t.active) return "'" + s.to + "' is already the active instance of role '" + s.role + "'";
  const auto from = active_of_locked(s.role);
  if (!from) return "role '" + s.role + "' has no active instance";
  if (s.strict) {
    const auto& a = expected_[*from];
    const auto& b = expected_[to->second];
    if (a.service != b.service)
      return "strict: '" + a.name + "' (service " + a.service + ") cannot hand its state to '" +
             b.name + "' (service " + b.service + ")";
    if (state_[*from].empty())
      return "strict: '" + a.name + "' (service " + a.service + ") exports no state";
  }
  return "";
}

void Coordinator::reply_locked(const PendingSwap& s, bool accepted, StepIndex step,
                               const std::string& why) {
  if (s.mode != "requested") return;
  SwapReply r;
  r.request_id = s.request_id;
  r.accepted = accepted;
  r.step = step;
  r.detail = why.substr(0, 1000);
  swap_reply_writer_.write(r);
}

void Coordinator::on_swap_request(const SwapRequest& r) {
  std::lock_guard<std::mutex> lock(mu_);
  PendingSwap s{r.at_step, r.role, r.to, r.strict, "requested", r.request_id};
  const StepIndex boundary = std::max<StepIndex>(current_ + 1, 1);
  if (r.at_time_ns >= 0) s.at_step = (r.at_time_ns + config_.step_ns - 1) / config_.step_ns;
  if (s.at_step < 0) s.at_step = boundary;
  std::string why;
  if (finished_ || !failure_.empty())
    why = "the run is over";
  else if (s.at_step < boundary)
    why = "step " + std::to_string(s.at_step) + " has already started (the run is at step " +
          std::to_string(current_) + ")";
  else if (s.at_step >= config_.steps)
    why = "step " + std::to_string(s.at_step) + " is past the end of the run (" +
          std::to_string(config_.steps) + " steps)";
  else
    why = check_swap_locked(s);
  if (!why.empty()) {
    event_locked({{"step", current_},
                  {"kind", "swap_refused"},
                  {"participant", r.to},
                  {"role", r.role},
                  {"detail", why}});
    reply_locked(s, false, -1, why);
    return;
  }
  swaps_.push_back(s);
}

void Coordinator::apply_swaps_locked(StepIndex k) {
  for (auto it = swaps_.begin(); it != swaps_.end();) {
    if (it->at_step > k) {
      ++it;
      continue;
    }
    const PendingSwap s = *it;
    it = swaps_.erase(it);
    const std::string why = check_swap_locked(s);
    if (!why.empty()) {
      event_locked({{"step", k},
                    {"kind", "swap_refused"},
                    {"participant", s.to},
                    {"role", s.role},
                    {"mode", s.mode},
                    {"detail", why}});
      reply_locked(s, false, -1, why);
      continue;
    }
    const std::size_t from = *active_of_locked(s.role);
    const std::size_t to = index_.at(s.to);
    const bool exits = expected_[from].exit_after_swap;
    if (exits) roster_.entries[from].present = false;
    const bool same_service = expected_[from].service == expected_[to].service;
    const std::string blob = hand_over_locked(from, to, k);
    event_locked(
        {{"step", k},
         {"t", to_seconds(step_start(k, config_.step_ns))},
         {"kind", "swap"},
         {"participant", s.to},
         {"role", s.role},
         {"from", expected_[from].name},
         {"to", s.to},
         {"mode", s.mode},
         {"handover_bytes", state_blob_bytes(blob)},
         {"detail", std::string(same_service ? (blob.empty() ? "same service, no state exported"
                                                             : "state handed over")
                                             : "different service: starts from the current "
                                               "measurement") +
                        (exits ? "; the outgoing instance exits"
                               : "; the outgoing instance "
                                 "stays as a standby")}});
    reply_locked(s, true, k, "applied at step " + std::to_string(k));
  }
}

std::string Coordinator::hand_over_locked(std::size_t from, std::size_t to, StepIndex k) {
  roster_.entries[from].active = false;
  roster_.entries[from].shadow = expected_[from].shadow;
  roster_.entries[to].active = true;
  roster_.entries[to].shadow = false;
  // Only an instance of the same service can import the outgoing one's state.
  const std::string blob =
      expected_[from].service == expected_[to].service ? state_[from] : std::string();
  handover_[to] = Handover{k, expected_[from].name, blob};
  publish_roster_locked(k);
  return blob;
}

bool Coordinator::awaited_locked(std::size_t i) const {
  return roster_.entries[i].present && expected_[i].reports_done && !done_flags_[i];
}

std::optional<std::size_t> Coordinator::stall_root_locked(std::string& report) const {
  std::optional<std::size_t> first, root;
  for (std::size_t i = 0; i < expected_.size(); ++i) {
    if (!awaited_locked(i)) continue;
    if (!first) first = i;
    std::string from;
    bool waits_on_awaited = false;
    for (const auto& src : expected_[i].sources) {
      from += (from.empty() ? "" : ", ") + src;
      if (awaited_locked(index_.at(src))) waits_on_awaited = true;
    }
    // The root of the stall is a missing reporter none of whose sources is missing too (a
    // plant waiting on a stalled controller is not the one to fail over or abort on).
    if (!waits_on_awaited && !root) root = i;
    report += (report.empty() ? "" : "; ") + describe_locked(i) + " has not reported it" +
              (from.empty() ? "" : " (it waits on the outputs of " + from + ")");
  }
  return root ? root : first;
}

std::string Coordinator::participant_lost(const std::string& name, const std::string& reason) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = index_.find(name);
  if (it == index_.end()) return "";
  std::string abort = lost_locked(it->second, reason);
  fail_locked(it->second, abort);
  cv_.notify_all();
  return abort;
}

std::string Coordinator::lost_locked(std::size_t i, const std::string& reason) {
  RosterEntry& e = roster_.entries[i];
  if (!e.present || finished_) return "";  // already handled, swapped out, or the run is over
  const ExpectedParticipant& x = expected_[i];
  const StepIndex k = std::max<StepIndex>(current_, 0);
  const std::string who = describe_locked(i);
  e.present = false;
  judge_.forget(i);  // one verdict per participant
  const std::string policy = x.fault_policy;
  if (!e.active) {
    e.shadow = false;
    publish_roster_locked(k);
    event_locked({{"step", k},
                  {"kind", "standby_lost"},
                  {"participant", x.name},
                  {"detail", "standby " + who + " lost at step " + std::to_string(k) + ": " +
                                 reason + "; the run goes on without it"}});
    maybe_advance_locked();
    return "";
  }
  if (policy == "failover") {
    std::optional<std::size_t> standby;
    for (std::size_t j = 0; j < expected_.size(); ++j)
      if (j != i && roster_.entries[j].role == x.role && roster_.entries[j].present) {
        standby = j;
        break;
      }
    if (standby && driving_) {
      const std::size_t j = *standby;
      const std::string blob = hand_over_locked(i, j, k);
      event_locked({{"step", k},
                    {"t", to_seconds(step_start(k, config_.step_ns))},
                    {"kind", "failover"},
                    {"participant", x.name},
                    {"role", x.role},
                    {"from", x.name},
                    {"to", expected_[j].name},
                    {"mode", "failover"},
                    {"handover_bytes", state_blob_bytes(blob)},
                    {"detail", who + " lost at step " + std::to_string(k) + ": " + reason + "; '" +
                                   expected_[j].name + "' promoted, step " + std::to_string(k) +
                                   " granted again"}});
      done_flags_[i] = 0;
      grant_locked(k, true);
      maybe_advance_locked();
      return "";
    }
  }
  if (policy == "pause" && driving_) {
    paused_for_ = x.name;
    pause_since_ = std::chrono::steady_clock::now();
    publish_roster_locked(k);
    event_locked(
        {{"step", k},
         {"kind", "paused"},
         {"participant", x.name},
         {"detail", who + " lost at step " + std::to_string(k) + ": " + reason +
                        "; waiting up to " + std::to_string(options_.pause_timeout.count() / 1000) +
                        " s for a replacement under the same name"}});
    return "";
  }
  e.present = true;  // still in the roster as it was: the run ends here
  return "participant " + who + " lost at step " + std::to_string(k) + ": " + reason;
}

void Coordinator::on_done(const StepDone& d) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = index_.find(d.name);
  if (it == index_.end()) return;  // not in the roster: ignored
  const std::size_t i = it->second;
  if (!roster_.entries[i].present) return;  // a lost or swapped-out instance
  judge_.on_sample(i, std::chrono::steady_clock::now());
  if (d.status == StepStatus::failed) {
    if (failure_.empty()) {
      failure_ =
          "participant '" + d.name + "' failed at step " + std::to_string(d.step) + ": " + d.detail;
      failed_participant_ = d.name;
    }
    cv_.notify_all();
    return;
  }
  if (!d.state.empty()) state_[i] = d.state;
  if (!driving_ || d.step != current_ || done_flags_[i]) return;  // duplicate or stale
  if (!expected_[i].reports_done) return;
  done_flags_[i] = 1;
  maybe_advance_locked();
}

void Coordinator::maybe_advance_locked() {
  // Not past a failure: the step a loss names must be the manifest's `steps` (the done
  // listener would otherwise go on granting until the drive loop sees the failure).
  if (!driving_ || finished_ || !paused_for_.empty() || !failure_.empty()) return;
  if (grant_pending_) return;  // this step is complete; the next one waits for its release
  for (std::size_t i = 0; i < expected_.size(); ++i)
    if (awaited_locked(i)) return;
  completed_ = current_ + 1;
  t_last_done_ = std::chrono::steady_clock::now();
  cv_.notify_all();
  if (pacer_) pacer_->step_done(current_, t_last_done_);
  if (completed_ >= config_.steps) {
    finished_ = true;
    return;
  }
  if (pacer_ && t_last_done_ < pacer_->release_time(current_ + 1)) {
    grant_pending_ = true;  // the drive loop grants it at its release time
    return;
  }
  grant_next_locked();
}

void Coordinator::grant_next_locked() {
  grant_pending_ = false;
  ++current_;
  std::fill(done_flags_.begin(), done_flags_.end(), 0);
  const std::uint32_t before = roster_.version;
  apply_swaps_locked(current_);
  grant_locked(current_, roster_.version != before);
}

nlohmann::json Coordinator::pace_report() const {
  std::lock_guard<std::mutex> lock(mu_);
  if (!pacer_) return nullptr;
  return {{"factor", pacer_->factor()},
          {"deadline_misses", pacer_->deadline_misses()},
          {"worst_lateness_s", pacer_->worst_lateness_s()},
          {"worst_step", pacer_->worst_step()}};
}

DriveOutcome Coordinator::drive(const std::function<void(const DriveProgress&)>& on_progress,
                                const std::function<std::string()>& abort_check) {
  std::unique_lock<std::mutex> lock(mu_);
  driving_ = true;
  current_ = 0;
  t_first_grant_ = t_last_done_ = std::chrono::steady_clock::now();
  if (options_.pace > 0) {
    pacer_.emplace(options_.pace, config_.step_ns);
    pacer_->start(t_first_grant_);
  }
  // Every participant is ready and heartbeating: silence is counted from here.
  for (std::size_t i = 0; i < expected_.size(); ++i) judge_.on_sample(i, t_first_grant_);
  grant_locked(0, true);  // swaps start at step 1 at the earliest (scenario and requests)
  StepIndex last_seen = -1;
  auto last_progress_print = std::chrono::steady_clock::now();
  auto last_change = last_progress_print;
  auto last_regrant = last_progress_print;
  auto last_heartbeat = last_progress_print;
  // The judge probes local processes every quarter lease, so a frozen one is named within
  // about a lease (and every 100 ms at most, for long leases).
  const auto tick = std::clamp<std::chrono::milliseconds>(
      options_.lease / 4, std::chrono::milliseconds(20), std::chrono::milliseconds(100));
  while (!finished_ && failure_.empty()) {
    if (grant_pending_)
      cv_.wait_until(lock, std::min(std::chrono::steady_clock::now() + tick,
                                    pacer_->release_time(current_ + 1)));
    else
      cv_.wait_for(lock, tick);
    auto now = std::chrono::steady_clock::now();
    if (grant_pending_ && failure_.empty() && paused_for_.empty() &&
        now >= pacer_->release_time(current_ + 1)) {
      grant_next_locked();
      now = std::chrono::steady_clock::now();
    }
    judge_locked(now);
    if (finished_ || !failure_.empty()) break;
    if (now - last_heartbeat >= options_.lease / 2) {
      // A sample on our liveliness topic: participants count it as proof of life after a
      // lapse, whatever their vendor makes of liveliness (see liveness.hpp).
      orchestrator_alive_writer_.write(self_);
      last_heartbeat = now;
    }
    if (completed_ != last_seen || !paused_for_.empty() || grant_pending_) {
      if (completed_ != last_seen) last_seen = completed_;
      last_change = last_regrant = now;
    } else if (now - last_regrant > std::chrono::milliseconds(500) && !finished_) {
      // No step completed for a while: re-send the grant (idempotent for participants).
      grant_locked(current_, true);
      last_regrant = now;
    }
    if (!paused_for_.empty() && now - pause_since_ > options_.pause_timeout && failure_.empty()) {
      failure_ = "no replacement for '" + paused_for_ + "' joined within " +
                 std::to_string(options_.pause_timeout.count() / 1000) + " s (policy pause)";
      failed_participant_ = paused_for_;
    }
    if (paused_for_.empty() && !finished_ && failure_.empty() &&
        now - last_change > options_.step_deadline) {
      // The step deadline: name who has not reported, and whose outputs they wait on.
      std::string missing;
      std::optional<std::size_t> first = stall_root_locked(missing);
      std::string reason = "step " + std::to_string(current_) + " not done within " +
                           std::to_string(options_.step_deadline.count()) + " ms: " + missing;
      // Who is really stuck: a process of the run that is stopped now (not yet for a lease)
      // outranks the reasoning over who waits on whom, which cannot see a participant whose
      // done is implied (a controller between sensor and plant reports none).
      for (std::size_t i = 0; i < expected_.size(); ++i) {
        if (!roster_.entries[i].present) continue;
        const auto p = probe_locked(i);
        if (p && p->state != ProcessState::running) {
          first = i;
          reason += "; " + describe_locked(i) + " is " + to_string(p->state) + " (state " +
                    std::string(1, p->code) + ")";
          break;
        }
      }
      last_change = now;
      if (first) fail_locked(*first, lost_locked(*first, "missed the step deadline; " + reason));
    }
    if (on_progress && now - last_progress_print >= std::chrono::milliseconds(250)) {
      last_progress_print = now;
      DriveProgress p{completed_, config_.steps,
                      std::chrono::duration<double>(now - t_first_grant_).count()};
      lock.unlock();
      on_progress(p);
      lock.lock();
    }
    if (finished_ || !failure_.empty()) break;
    lock.unlock();
    std::string abort = abort_check ? abort_check() : "";
    lock.lock();
    if (!abort.empty() && failure_.empty() && !finished_) failure_ = abort;
  }
  driving_ = false;
  for (std::size_t i = 0; i < expected_.size(); ++i)
    if (liveliness_events_[i] > kLivelinessEventsKept)
      event_locked({{"step", std::max<StepIndex>(current_, 0)},
                    {"kind", "liveliness_lapsed"},
                    {"participant", expected_[i].name},
                    {"detail", std::to_string(liveliness_events_[i] - kLivelinessEventsKept) +
                                   " more liveliness lapses and regains of " + describe_locked(i) +
                                   " not listed"}});
  for (const auto& s : swaps_)
    reply_locked(s, false, -1, "the run ended before step " + std::to_string(s.at_step));
  if (on_progress && finished_) {
    DriveProgress p{completed_, config_.steps,
                    std::chrono::duration<double>(t_last_done_ - t_first_grant_).count()};
    lock.unlock();
    on_progress(p);
    lock.lock();
  }
  DriveOutcome out;
  out.completed = finished_;
  out.steps_done = completed_;
  out.wall_s = std::chrono::duration<double>(t_last_done_ - t_first_grant_).count();
  out.failure = failure_;
  out.failed_participant = failed_participant_;
  return out;
}

void Coordinator::shutdown(RunStatus status, StepIndex last_step, const std::string& reason) {
  Shutdown s;
  s.status = status;
  s.last_step = last_step;
  s.reason = reason.substr(0, 1000);
  shutdown_writer_.write(s);
}

bool Coordinator::wait_finished(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mu_);
  return cv_.wait_for(lock, timeout, [&] {
    for (std::size_t i = 0; i < expected_.size(); ++i) {
      if (!roster_.entries[i].present) continue;
      auto it = announcements_.find(expected_[i].name);
      if (it == announcements_.end()) return false;
      if (it->second.state != ParticipantState::finished &&
          it->second.state != ParticipantState::failed)
        return false;
    }
    return true;
  });
}

std::map<std::string, Announcement> Coordinator::announcements() const {
  std::lock_guard<std::mutex> lock(mu_);
  return announcements_;
}

std::vector<ParticipantEvent> Coordinator::events() const {
  std::lock_guard<std::mutex> lock(mu_);
  return events_;
}

std::vector<nlohmann::json> Coordinator::run_events() const {
  std::lock_guard<std::mutex> lock(mu_);
  return run_events_;
}

Roster Coordinator::roster() const {
  std::lock_guard<std::mutex> lock(mu_);
  return roster_;
}

std::vector<std::string> Coordinator::strays() const {
  std::lock_guard<std::mutex> lock(mu_);
  return strays_;
}

}  // namespace cosim
