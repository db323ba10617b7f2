#include "cosim/orchestrator/coordinator.hpp"

#include <algorithm>

#include "cosim/core/signal_flag.hpp"

namespace cosim {

Coordinator::Coordinator(Vendor vendor, const RunConfig& config, std::uint32_t domain,
                         std::vector<ExpectedParticipant> expected)
    : config_(config), expected_(std::move(expected)) {
  for (std::size_t i = 0; i < expected_.size(); ++i) index_[expected_[i].name] = i;
  done_flags_.assign(expected_.size(), 0);
  TransportOptions topts;
  topts.partition = topics::partition(config.run_id);
  topts.domain = domain;
  transport_ = make_transport(vendor, topts);
  config_writer_ = make_writer<RunConfig>(*transport_, topics::kRunConfig, topics::config_qos());
  roster_writer_ = make_writer<Roster>(*transport_, topics::kRoster, topics::roster_qos());
  for (const auto& e : expected_) {
    grant_writers_.push_back(
        make_writer<StepGrant>(*transport_, topics::grant(e.name), topics::grant_qos()));
    if (e.reports_done) ++reporters_;
  }
  shutdown_writer_ = make_writer<Shutdown>(*transport_, topics::kShutdown, topics::shutdown_qos());
  announce_reader_ = make_reader<Announcement>(
      *transport_, topics::kAnnouncement, topics::announcement_qos(),
      [this](const Announcement& a) {
        std::lock_guard<std::mutex> lock(mu_);
        if (!index_.count(a.name)) {
          // A process on our partition that is not in the roster: reported, never used.
          if (std::find(strays_.begin(), strays_.end(), a.name) == strays_.end())
            strays_.push_back(a.name);
          return;
        }
        announcements_[a.name] = a;
        if (a.state == ParticipantState::failed && failure_.empty()) {
          failure_ = "participant '" + a.name + "' failed: " + a.detail;
          failed_participant_ = a.name;
        }
        cv_.notify_all();
      });
  done_reader_ = make_reader<StepDone>(*transport_, topics::kDone, topics::done_qos(),
                                       [this](const StepDone& d) { on_done(d); });
  event_reader_ = make_reader<ParticipantEvent>(
      *transport_, topics::kEvent, topics::event_qos(), [this](const ParticipantEvent& e) {
        std::lock_guard<std::mutex> lock(mu_);
        if (index_.count(e.name)) events_.push_back(e);  // roster members only
      });
  config_writer_.write(config_);
  Roster roster;
  roster.version = 1;
  for (const auto& e : expected_) roster.entries.push_back(RosterEntry{e.name, e.role, true});
  roster_writer_.write(roster);
}

Coordinator::~Coordinator() {
  event_reader_ = {};
  done_reader_ = {};
  announce_reader_ = {};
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

void Coordinator::grant_locked(StepIndex k, bool to_all) {
  StepGrant g;
  g.step = k;
  g.t_ns = step_start(k, config_.step_ns);
  g.roster_version = 1;
  for (std::size_t i = 0; i < expected_.size(); ++i)
    if (to_all || expected_[i].needs_grant) grant_writers_[i].write(g);
}

void Coordinator::on_done(const StepDone& d) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = index_.find(d.name);
  if (it == index_.end()) return;  // not in the roster: ignored
  if (d.status == StepStatus::failed) {
    if (failure_.empty()) {
      failure_ =
          "participant '" + d.name + "' failed at step " + std::to_string(d.step) + ": " + d.detail;
      failed_participant_ = d.name;
    }
    cv_.notify_all();
    return;
  }
  if (!driving_ || d.step != current_ || done_flags_[it->second]) return;  // duplicate or stale
  if (!expected_[it->second].reports_done) return;
  done_flags_[it->second] = 1;
  if (++done_count_ < reporters_) return;
  completed_ = current_ + 1;
  t_last_done_ = std::chrono::steady_clock::now();
  if (completed_ >= config_.steps) {
    finished_ = true;
    cv_.notify_all();
    return;
  }
  ++current_;
  std::fill(done_flags_.begin(), done_flags_.end(), 0);
  done_count_ = 0;
  grant_locked(current_, false);
}

DriveOutcome Coordinator::drive(const std::function<void(const DriveProgress&)>& on_progress,
                                const std::function<std::string()>& abort_check) {
  std::unique_lock<std::mutex> lock(mu_);
  driving_ = true;
  current_ = 0;
  t_first_grant_ = t_last_done_ = std::chrono::steady_clock::now();
  grant_locked(0, true);
  StepIndex last_seen = -1;
  auto last_progress_print = std::chrono::steady_clock::now();
  auto last_change = last_progress_print;
  while (!finished_ && failure_.empty()) {
    cv_.wait_for(lock, std::chrono::milliseconds(100));
    const auto now = std::chrono::steady_clock::now();
    if (completed_ != last_seen) {
      last_seen = completed_;
      last_change = now;
    } else if (now - last_change > std::chrono::milliseconds(500) && !finished_) {
      // No step completed for a while: re-send the grant (idempotent for participants).
      grant_locked(current_, true);
      last_change = now;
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
    for (const auto& e : expected_) {
      auto it = announcements_.find(e.name);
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

std::vector<std::string> Coordinator::strays() const {
  std::lock_guard<std::mutex> lock(mu_);
  return strays_;
}

}  // namespace cosim
