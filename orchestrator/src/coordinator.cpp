#include "cosim/orchestrator/coordinator.hpp"

#include <unistd.h>

#include <algorithm>

#include "cosim/core/signal_flag.hpp"

namespace cosim {
namespace {

// At most this many liveliness events per participant go into the manifest (a loaded machine
// with a short lease lapses often; the count of the rest is told in one more event).
constexpr int kLivelinessEventsKept = 10;
// How long an aborting run waits for the steps before a failure to complete (drive()).
constexpr std::chrono::seconds kDrainTimeout{5};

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

protocol::CoordinatorRules rules_of(const RunConfig& config, const CoordinatorOptions& o) {
  protocol::CoordinatorRules r;
  r.run_id = config.run_id;
  r.step_ns = config.step_ns;
  r.steps = config.steps;
  r.step_deadline = o.step_deadline;
  r.pause_timeout = o.pause_timeout;
  r.swaps = o.swaps;
  r.paced = o.pace > 0;
  r.window = o.window;
  r.this_host = this_host_name();
  return r;
}

}  // namespace

Coordinator::Coordinator(Vendor vendor, const RunConfig& config, std::uint32_t domain,
                         std::vector<ExpectedParticipant> expected, CoordinatorOptions options)
    : config_(config),
      options_(std::move(options)),
      core_(std::move(expected), rules_of(config_, options_)),
      judge_(core_.expected().size(), judge_options(options_)) {
  const auto& expected_ = core_.expected();
  const std::size_t n = expected_.size();
  remote_.assign(n, 0);
  liveliness_events_.assign(n, 0);
  ever_alive_.assign(n, 0);

  TransportOptions topts;
  topts.partition = topics::partition(config.run_id);
  topts.domain = domain;
  topts.security = options_.security;
  transport_ = make_transport(vendor, topts);
  if (options_.run_id_check.count() > 0) refuse_if_run_id_in_use(options_.run_id_check);
  {
    Announcement self;
    self.run_id = config.run_id;
    self.name = "orchestrator";
    self.service = "cosim";
    self.pid = static_cast<std::int32_t>(getpid());
    self.host = this_host_name();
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
        const auto i = core_.index_of(e.name);
        if (!i) return;  // roster members only
        events_.push_back(e);
        judge_.on_sample(*i, std::chrono::steady_clock::now());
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
  roster_writer_.write(core_.roster());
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

void Coordinator::send_locked() {
  // A paced run may release the next step at once (its release time has passed), which is
  // another round of actions: hence the loop.
  while (true) {
    for (const auto& a : out_.admissions) admission_writer_.write(a);
    for (const auto& r : out_.rosters) roster_writer_.write(r);
    for (const auto& g : out_.grants) grant_writers_[g.to].write(g.grant);
    for (const auto& r : out_.swap_replies) swap_reply_writer_.write(r);
    for (std::size_t i : out_.verdicts) judge_.forget(i);
    const bool completed = out_.completed_step.has_value();
    const StepIndex step = completed ? *out_.completed_step : -1;
    out_.clear();
    if (!completed) break;
    t_last_done_ = std::chrono::steady_clock::now();
    // drive() needs a completed step at once only to release a paced step or to end the run;
    // otherwise its tick is soon enough, and waking it at every step costs a futex wake and a
    // context switch per step on the critical path's cores.
    if (pacer_ || core_.finished() || !core_.failure().empty()) cv_.notify_all();
    if (!pacer_) break;
    pacer_->step_done(step, t_last_done_);
    if (!core_.grant_pending() || t_last_done_ < pacer_->release_time(core_.current() + 1)) break;
    core_.release_next(out_);
  }
}

void Coordinator::set_launched(const std::string& name, int pid) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto i = core_.index_of(name);
  if (!i) return;
  core_.set_launched(*i, pid);
  judge_.set_exit_watched(*i, true);
}

void Coordinator::set_remote(const std::string& name) {
  std::lock_guard<std::mutex> lock(mu_);
  if (const auto i = core_.index_of(name)) remote_[*i] = 1;
}

std::optional<ProcessProbe> Coordinator::probe_locked(std::size_t i) const {
  if (remote_[i]) return std::nullopt;
  pid_t pid = 0;
  if (const Announcement* a = core_.announcement_of(i)) {
    if (a->host != this_host_name()) return std::nullopt;  // not ours to look at
    pid = a->pid;
  } else {
    pid = core_.launched_pid(i);
  }
  if (pid <= 0) return std::nullopt;
  // Every participant carries the run id on its command line (--run ID): a pid that no longer
  // does was reused by someone else after ours exited.
  return probe_process(pid, config_.run_id);
}

void Coordinator::judge_locked(std::chrono::steady_clock::time_point now) {
  const auto findings = judge_.tick(now, [this](std::size_t i) -> std::optional<ProcessProbe> {
    if (!core_.present(i)) return std::nullopt;
    return probe_locked(i);
  });
  for (const auto& f : findings) {
    const std::size_t i = f.who;
    if (f.kind == LivenessJudge::Kind::lost) {
      core_.on_lost(i, f.detail, now, out_);
      send_locked();
      continue;
    }
    const int n = ++liveliness_events_[i];
    if (n > kLivelinessEventsKept) continue;  // counted, told at the end of drive()
    core_.record({{"step", std::max<StepIndex>(core_.current(), 0)},
                  {"kind", f.kind == LivenessJudge::Kind::lapsed ? "liveliness_lapsed"
                                                                 : "liveliness_regained"},
                  {"participant", core_.expected()[i].name},
                  {"detail", core_.describe(i) + ": " + f.detail}});
  }
}

void Coordinator::on_announcement(const Announcement& a) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto now = std::chrono::steady_clock::now();
  if (core_.on_announcement(a, out_)) judge_.on_sample(*core_.index_of(a.name), now);
  send_locked();
  cv_.notify_all();
}

void Coordinator::on_done(const StepDone& d) {
  std::lock_guard<std::mutex> lock(mu_);
  if (core_.on_done(d, out_))
    judge_.on_sample(*core_.index_of(d.name), std::chrono::steady_clock::now());
  send_locked();
  // A failure, or a done after it: drive() ends the run, or waits for the drain (drained()).
  if (d.status == StepStatus::failed || !core_.failure().empty()) cv_.notify_all();
}

void Coordinator::on_swap_request(const SwapRequest& r) {
  std::lock_guard<std::mutex> lock(mu_);
  core_.on_swap_request(r, out_);
  send_locked();
}

std::string Coordinator::participant_lost(const std::string& name, const std::string& reason) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto i = core_.index_of(name);
  if (!i) return "";
  const std::string abort = core_.on_lost(*i, reason, std::chrono::steady_clock::now(), out_);
  send_locked();
  cv_.notify_all();
  return abort;
}

std::optional<std::string> Coordinator::wait_ready(
    std::chrono::milliseconds timeout, const std::function<std::string()>& abort_check) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock<std::mutex> lock(mu_);
  while (true) {
    if (!core_.failure().empty()) return core_.failure();
    const std::vector<std::string> missing = core_.not_ready();
    if (missing.empty()) return std::nullopt;
    lock.unlock();
    std::string abort = abort_check ? abort_check() : "";
    lock.lock();
    if (!abort.empty()) return abort;
    if (std::chrono::steady_clock::now() >= deadline) {
      std::string names;
      for (const auto& m : missing) names += (names.empty() ? "" : ", ") + m;
      return "participants not ready within " + std::to_string(timeout.count() / 1000) +
             " s: " + names;
    }
    cv_.wait_for(lock, std::chrono::milliseconds(50));
  }
}

bool Coordinator::wait_announced(const std::vector<std::string>& names,
                                 std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mu_);
  // on_announcement wakes cv_.
  return cv_.wait_for(lock, timeout, [&] {
    return std::all_of(names.begin(), names.end(), [&](const std::string& n) {
      const auto i = core_.index_of(n);
      return i && core_.announcement_of(*i) != nullptr;
    });
  });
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
  t_first_grant_ = t_last_done_ = std::chrono::steady_clock::now();
  if (options_.pace > 0) {
    pacer_.emplace(options_.pace, config_.step_ns);
    pacer_->start(t_first_grant_);
  }
  // Every participant is ready and heartbeating: silence is counted from here.
  for (std::size_t i = 0; i < core_.expected().size(); ++i) judge_.on_sample(i, t_first_grant_);
  core_.start(t_first_grant_, out_);
  send_locked();
  auto last_progress_print = std::chrono::steady_clock::now();
  auto last_heartbeat = last_progress_print;
  // The judge probes local processes every quarter lease, so a frozen one is named within
  // about a lease (and every 100 ms at most, for long leases).
  const auto tick = std::clamp<std::chrono::milliseconds>(
      options_.lease / 4, std::chrono::milliseconds(20), std::chrono::milliseconds(100));
  // For the step deadline: a participant whose process is not running now.
  const protocol::ProcessCheck stopped = [this](std::size_t i) -> std::optional<std::string> {
    const auto p = probe_locked(i);
    if (!p || p->state == ProcessState::running) return std::nullopt;
    return std::string(to_string(p->state)) + " (state " + std::string(1, p->code) + ")";
  };
  auto over = [&] { return core_.finished() || !core_.failure().empty(); };
  while (!over()) {
    if (core_.grant_pending())
      cv_.wait_until(lock, std::min(std::chrono::steady_clock::now() + tick,
                                    pacer_->release_time(core_.current() + 1)));
    else
      cv_.wait_for(lock, tick);
    auto now = std::chrono::steady_clock::now();
    if (core_.grant_pending() && now >= pacer_->release_time(core_.current() + 1)) {
      core_.release_next(out_);
      send_locked();
      now = std::chrono::steady_clock::now();
    }
    judge_locked(now);
    if (over()) break;
    if (now - last_heartbeat >= options_.lease / 2) {
      // A sample on our liveliness topic: participants count it as proof of life after a
      // lapse, whatever their vendor makes of liveliness (see liveness.hpp).
      orchestrator_alive_writer_.write(self_);
      last_heartbeat = now;
    }
    core_.tick(now, stopped, out_);
    send_locked();
    if (on_progress && now - last_progress_print >= std::chrono::milliseconds(250)) {
      last_progress_print = now;
      DriveProgress p{core_.completed(), config_.steps,
                      std::chrono::duration<double>(now - t_first_grant_).count()};
      lock.unlock();
      on_progress(p);
      lock.lock();
    }
    if (over()) break;
    lock.unlock();
    std::string abort = abort_check ? abort_check() : "";
    lock.lock();
    if (!abort.empty()) core_.fail(abort);
  }
  for (std::size_t i = 0; i < core_.expected().size(); ++i)
    if (liveliness_events_[i] > kLivelinessEventsKept)
      core_.record({{"step", std::max<StepIndex>(core_.current(), 0)},
                    {"kind", "liveliness_lapsed"},
                    {"participant", core_.expected()[i].name},
                    {"detail", std::to_string(liveliness_events_[i] - kLivelinessEventsKept) +
                                   " more liveliness lapses and regains of " + core_.describe(i) +
                                   " not listed"}});
  if (const auto last = core_.drain_to()) {
    // A participant failed inside a lookahead window: the others complete the steps before
    // its failure first (their dones and record batches lag behind inside a window), so the
    // run keeps what strict lock step would have kept. Bounded: one that cannot finish them
    // (stalled, gone) leaves the steps its dones said.
    Shutdown s;
    s.status = RunStatus::draining;
    s.last_step = *last;
    s.reason = core_.failure().substr(0, 1000);
    shutdown_writer_.write(s);
    cv_.wait_for(lock, kDrainTimeout, [&] { return core_.drained(); });
    core_.end_drain();
  }
  core_.end(out_);
  send_locked();
  if (on_progress && core_.finished()) {
    DriveProgress p{core_.completed(), config_.steps,
                    std::chrono::duration<double>(t_last_done_ - t_first_grant_).count()};
    lock.unlock();
    on_progress(p);
    lock.lock();
  }
  DriveOutcome out;
  out.completed = core_.finished();
  out.steps_done = core_.completed();
  out.wall_s = std::chrono::duration<double>(t_last_done_ - t_first_grant_).count();
  out.failure = core_.failure();
  out.failed_participant = core_.failed_participant();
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
  return cv_.wait_for(lock, timeout, [&] { return core_.all_finished(); });
}

std::map<std::string, Announcement> Coordinator::announcements() const {
  std::lock_guard<std::mutex> lock(mu_);
  return core_.announcements();
}

std::vector<ParticipantEvent> Coordinator::events() const {
  std::lock_guard<std::mutex> lock(mu_);
  return events_;
}

std::vector<nlohmann::json> Coordinator::run_events() const {
  std::lock_guard<std::mutex> lock(mu_);
  return core_.run_events();
}

Roster Coordinator::roster() const {
  std::lock_guard<std::mutex> lock(mu_);
  return core_.roster();
}

std::vector<std::string> Coordinator::strays() const {
  std::lock_guard<std::mutex> lock(mu_);
  return core_.strays();
}

}  // namespace cosim
