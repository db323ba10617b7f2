#include "cosim/protocol/step_coordinator.hpp"

#include <algorithm>

#include "cosim/core/state_blob.hpp"
#include "cosim/protocol/window.hpp"

namespace cosim::protocol {

StepCoordinator::StepCoordinator(std::vector<ExpectedParticipant> expected, CoordinatorRules rules)
    : expected_(std::move(expected)), rules_(std::move(rules)) {
  const std::size_t n = expected_.size();
  for (std::size_t i = 0; i < n; ++i) index_[expected_[i].name] = i;
  launched_pid_.assign(n, 0);
  state_.assign(n, "");
  state_step_.assign(n, -1);
  handover_.assign(n, Handover{});
  last_done_.assign(n, -1);
  rules_.window = rules_.paced ? 1 : std::max<StepIndex>(rules_.window, 1);
  for (const auto& s : rules_.swaps)
    swaps_.push_back(PendingSwap{s.at_step, s.role, s.to, s.strict, "scheduled", ""});
  roster_.version = 1;
  for (const auto& e : expected_)
    roster_.entries.push_back(RosterEntry{e.name, e.role, !e.standby, e.standby && e.shadow, true});
}

std::optional<std::size_t> StepCoordinator::index_of(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

void StepCoordinator::set_launched(std::size_t i, int pid) { launched_pid_[i] = pid; }

const Announcement* StepCoordinator::announcement_of(std::size_t i) const {
  auto it = announcements_.find(expected_[i].name);
  return it == announcements_.end() ? nullptr : &it->second;
}

std::string StepCoordinator::describe(std::size_t i) const {
  std::string s = "'" + expected_[i].name + "'";
  if (const Announcement* a = announcement_of(i))
    s += " (pid " + std::to_string(a->pid) + ", host " + a->host + ")";
  return s;
}

std::vector<std::string> StepCoordinator::not_ready() const {
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < expected_.size(); ++i) {
    const Announcement* a = announcement_of(i);
    if (!a)
      missing.push_back(expected_[i].name + " (never joined)");
    else if (a->state != ParticipantState::ready)
      missing.push_back(expected_[i].name + " (joined, not ready)");
  }
  return missing;
}

bool StepCoordinator::all_finished() const {
  for (std::size_t i = 0; i < expected_.size(); ++i) {
    if (!roster_.entries[i].present) continue;
    const Announcement* a = announcement_of(i);
    if (!a || (a->state != ParticipantState::finished && a->state != ParticipantState::failed))
      return false;
  }
  return true;
}

// ---- admission and announcements -----------------------------------------------------------

bool StepCoordinator::admit(std::size_t i, const Announcement& a, CoordinatorActions& out) {
  const std::string key = a.name + " " + std::to_string(a.pid) + " " + a.host;
  auto answered = answered_.find(key);
  if (answered != answered_.end()) return answered->second;
  auto holder = announcements_.find(a.name);
  const bool is_holder = holder != announcements_.end() && holder->second.pid == a.pid &&
                         holder->second.host == a.host;
  const bool is_launched = launched_pid_[i] == a.pid && a.host == rules_.this_host;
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
      held_by = "pid " + std::to_string(launched_pid_[i]) + " on host " + rules_.this_host +
                " (launched by this orchestrator)";
    }
  }
  Announcement answer = a;
  answer.run_id = rules_.run_id;
  answer.state = taken ? ParticipantState::failed : ParticipantState::ready;
  answer.detail =
      taken ? "the name '" + a.name + "' in run '" + rules_.run_id + "' is held by " + held_by : "";
  out.admissions.push_back(answer);
  answered_[key] = !taken;
  if (taken)
    record({{"step", std::max<StepIndex>(current_, 0)},
            {"kind", "name_taken"},
            {"participant", a.name},
            {"detail", "refused pid " + std::to_string(a.pid) + " on host " + a.host + ": " +
                           answer.detail.substr(0, 900)}});
  return !taken;
}

bool StepCoordinator::on_announcement(const Announcement& a, CoordinatorActions& out) {
  auto it = index_.find(a.name);
  if (it == index_.end()) {
    // A process on our partition that is not in the roster: reported, never used.
    if (std::find(strays_.begin(), strays_.end(), a.name) == strays_.end())
      strays_.push_back(a.name);
    return false;
  }
  const std::size_t i = it->second;
  if (!admit(i, a, out)) return false;  // an intruder under a name in use: never used
  // A replacement joining a paused run under the lost participant's name.
  if (!roster_.entries[i].present && paused_for_ == a.name && a.state == ParticipantState::ready) {
    announcements_[a.name] = a;
    roster_.entries[i].present = true;
    paused_for_.clear();
    publish_roster(current_, out);
    handover_[i] = Handover{current_, a.name, state_[i]};
    record({{"step", current_},
            {"kind", "resumed"},
            {"participant", a.name},
            {"detail", "replacement " + describe(i) + " joined; step " + std::to_string(current_) +
                           " granted again"}});
    last_done_[i] = current_ - 1;
    // Only the step to redo: the first grant a participant sees is where it starts, so the
    // window's end reaches the replacement with the next slide (once the step is done).
    grant(current_, true, out);
    return true;
  }
  if (!roster_.entries[i].present) return true;  // a lost participant's late announcements
  announcements_[a.name] = a;
  if (a.state == ParticipantState::failed)
    note_failure("participant '" + a.name + "' failed: " + a.detail, a.name);
  return true;
}

// ---- lock step -------------------------------------------------------------------------------

void StepCoordinator::publish_roster(StepIndex effective_step, CoordinatorActions& out) {
  ++roster_.version;
  roster_.effective_step = std::max<StepIndex>(effective_step, 0);
  out.rosters.push_back(roster_);
}

void StepCoordinator::grant(StepIndex k, bool to_all, CoordinatorActions& out) const {
  StepGrant g;
  g.step = k;
  g.t_ns = step_start(k, rules_.step_ns);
  g.roster_version = roster_.version;
  for (std::size_t i = 0; i < expected_.size(); ++i) {
    if (!roster_.entries[i].present) continue;
    if (!to_all && !expected_[i].needs_grant) continue;
    GrantMessage m{i, g};
    if (handover_[i].step == k) {
      m.grant.handover_from = handover_[i].from;
      m.grant.handover = handover_[i].blob;
    }
    out.grants.push_back(std::move(m));
  }
}

bool StepCoordinator::awaited(std::size_t i) const {
  return roster_.entries[i].present && expected_[i].reports_done && last_done_[i] < current_;
}

bool StepCoordinator::on_done(const StepDone& d, CoordinatorActions& out) {
  auto it = index_.find(d.name);
  if (it == index_.end()) return false;  // not in the roster: ignored
  const std::size_t i = it->second;
  if (!roster_.entries[i].present) return false;  // a lost or swapped-out instance
  if (d.status == StepStatus::failed) {
    if (failure_.empty() && !finished_) failed_step_ = d.step;
    // Every failed participant, the run's failure or one failing while the run drains: its
    // failed step is as far as it got.
    failed_at_.emplace(i, d.step);
    note_failure(
        "participant '" + d.name + "' failed at step " + std::to_string(d.step) + ": " + d.detail,
        d.name);
    return true;
  }
  if (!d.state.empty() && d.step >= state_step_[i]) {
    state_[i] = d.state;
    state_step_[i] = d.step;
  }
  // Participants step in order: a done of step k says every step up to k is done. Dones of
  // steps not granted yet cannot be real (ignored, like duplicates and stale ones).
  if (!driving_ || d.step <= last_done_[i] || d.step > granted_end_) return true;
  if (!expected_[i].reports_done) return true;
  last_done_[i] = d.step;
  if (d.step >= current_) maybe_advance(out);
  return true;
}

void StepCoordinator::maybe_advance(CoordinatorActions& out) {
  // Not past a failure: the step a loss names must be the manifest's `steps` (the done
  // listener would otherwise go on granting until the drive loop sees the failure).
  if (!driving_ || finished_ || !paused_for_.empty() || !failure_.empty()) return;
  if (grant_pending_) return;  // this step is complete; the next one waits for its release
  // Inside a window, dones of later steps may be in already: several steps can complete here.
  bool advanced = false;
  while (true) {
    for (std::size_t i = 0; i < expected_.size(); ++i)
      if (awaited(i)) {
        if (advanced) slide_window(out);
        return;
      }
    completed_ = current_ + 1;
    out.completed_step = current_;
    if (completed_ >= rules_.steps) {
      finished_ = true;
      return;
    }
    if (rules_.paced) {
      grant_pending_ = true;  // the adapter releases it at its release time
      return;
    }
    ++current_;
    advanced = true;
  }
}

void StepCoordinator::slide_window(CoordinatorActions& out) {
  StepIndex end = window_end(current_, rules_.window, rules_.steps - 1);
  if (end <= granted_end_) return;
  // Swaps land only on the first step after a granted window, once every step before it is
  // done: then nobody has computed past it, the outgoing instance's done of the step before
  // carries the state to hand over, and the roster's effective steps only grow with its
  // version (what ParticipantStepper::roster_for relies on). A window that would reach past a
  // pending swap is cut at the step before it (participants report a done at the end of an
  // explicit grant). With a window of 1, every step is such a boundary.
  const StepIndex boundary = granted_end_ + 1;
  const bool due = std::any_of(swaps_.begin(), swaps_.end(),
                               [&](const PendingSwap& s) { return s.at_step <= boundary; });
  if (due && current_ < boundary) return;  // the steps before it are not all done yet
  const std::uint32_t before = roster_.version;
  if (due) apply_swaps(boundary, out);
  for (const auto& s : swaps_)  // every one left lands after the boundary
    if (s.at_step <= end) end = s.at_step - 1;
  granted_end_ = end;
  const bool changed = roster_.version != before;
  // The swap's own step first, to everyone: its grant carries the handover, imported before
  // the step runs; then the window's end.
  if (changed) grant(boundary, true, out);
  if (!changed || end > boundary) grant(end, changed, out);
}

void StepCoordinator::regrant_under_new_roster(StepIndex k, CoordinatorActions& out) {
  // Step k again (the step to redo first), and the window's end, so that every step already
  // granted names the new version.
  grant(k, true, out);
  if (granted_end_ > k) grant(granted_end_, true, out);
}

void StepCoordinator::grant_next(CoordinatorActions& out) {
  grant_pending_ = false;
  ++current_;
  slide_window(out);
}

void StepCoordinator::release_next(CoordinatorActions& out) {
  if (!grant_pending_ || !failure_.empty() || !paused_for_.empty()) return;
  grant_next(out);
}

void StepCoordinator::start(Time now, CoordinatorActions& out) {
  driving_ = true;
  current_ = 0;
  granted_end_ = 0;
  last_seen_ = completed_;  // the deadline and re-sends count from the first grant
  last_change_ = last_regrant_ = now;
  // Step 0 alone, to everyone: a participant starts at the first grant it sees, so the window
  // opens only once step 0 is done (then every participant has started). Swaps start at step 1
  // at the earliest (scenario and requests).
  grant(0, true, out);
}

void StepCoordinator::fail(const std::string& why, const std::string& participant) {
  if (!failure_.empty() || finished_ || why.empty()) return;
  failure_ = why;
  failed_participant_ = participant;
}

void StepCoordinator::note_failure(const std::string& why, const std::string& participant) {
  if (!failure_.empty()) return;
  failure_ = why;
  failed_participant_ = participant;
}

void StepCoordinator::fail_for(std::size_t i, const std::string& abort) {
  if (!abort.empty()) fail(abort, expected_[i].name);
}

void StepCoordinator::tick(Time now, const ProcessCheck& stopped, CoordinatorActions& out) {
  if (finished_ || !failure_.empty()) return;
  if (completed_ != last_seen_ || !paused_for_.empty() || grant_pending_) {
    last_seen_ = completed_;
    last_change_ = last_regrant_ = now;
  } else if (now - last_regrant_ > rules_.regrant_after) {
    // No step completed for a while: re-send the grants (idempotent for participants), the
    // step to do first so that a participant that missed everything starts there.
    grant(current_, true, out);
    if (granted_end_ > current_) grant(granted_end_, true, out);
    last_regrant_ = now;
  }
  if (!paused_for_.empty() && now - pause_since_ > rules_.pause_timeout) {
    fail("no replacement for '" + paused_for_ + "' joined within " +
             std::to_string(rules_.pause_timeout.count() / 1000) + " s (policy pause)",
         paused_for_);
    return;
  }
  if (paused_for_.empty() && now - last_change_ > rules_.step_deadline) {
    // The step deadline: name who has not reported, and whose outputs they wait on.
    std::string missing;
    std::optional<std::size_t> first = stall_root(missing);
    std::string reason = "step " + std::to_string(current_) + " not done within " +
                         std::to_string(rules_.step_deadline.count()) + " ms: " + missing;
    // Who is really stuck: a process of the run that is stopped now (not yet for a lease)
    // outranks the reasoning over who waits on whom, which cannot see a participant whose
    // done is implied (a controller between sensor and plant reports none).
    if (stopped)
      for (std::size_t i = 0; i < expected_.size(); ++i) {
        if (!roster_.entries[i].present) continue;
        if (const auto state = stopped(i)) {
          first = i;
          reason += "; " + describe(i) + " is " + *state;
          break;
        }
      }
    last_change_ = now;
    if (first) on_lost(*first, "missed the step deadline; " + reason, now, out);
  }
}

std::optional<StepIndex> StepCoordinator::drain_to() const {
  if (!failed_step_ || finished_ || !driving_) return std::nullopt;
  const StepIndex last = *failed_step_ - 1;
  if (last < completed_) return std::nullopt;  // strict lock step: nothing done past it
  return last;
}

bool StepCoordinator::drained() const {
  const auto last = drain_to();
  if (!last) return true;
  for (std::size_t i = 0; i < expected_.size(); ++i)
    if (!failed_at_.count(i) && roster_.entries[i].present && expected_[i].reports_done &&
        last_done_[i] < *last)
      return false;
  return true;
}

void StepCoordinator::end_drain() {
  const auto last = drain_to();
  if (!last) return;
  // A failed participant completed every step before its failed one.
  StepIndex through = *last;
  for (std::size_t i = 0; i < expected_.size(); ++i) {
    if (!roster_.entries[i].present) continue;
    if (const auto f = failed_at_.find(i); f != failed_at_.end())
      through = std::min(through, f->second - 1);
    else if (expected_[i].reports_done)
      through = std::min(through, last_done_[i]);
  }
  completed_ = std::max(completed_, through + 1);
  failed_step_.reset();
}

void StepCoordinator::end(CoordinatorActions& out) {
  driving_ = false;
  for (const auto& s : swaps_) {
    const std::string why = "the run ended before step " + std::to_string(s.at_step);
    reply(s, false, -1, why, out);
    // Told "scheduled" long ago, its asker is gone: the run's record says it never landed.
    if (s.answered)
      record({{"step", current_},
              {"kind", "swap_refused"},
              {"participant", s.to},
              {"role", s.role},
              {"detail", why}});
  }
}

std::optional<std::size_t> StepCoordinator::stall_root(std::string& report) const {
  std::optional<std::size_t> first, root;
  for (std::size_t i = 0; i < expected_.size(); ++i) {
    if (!awaited(i)) continue;
    if (!first) first = i;
    std::string from;
    bool waits_on_awaited = false;
    for (const auto& src : expected_[i].sources) {
      from += (from.empty() ? "" : ", ") + src;
      auto s = index_.find(src);
      if (s != index_.end() && awaited(s->second)) waits_on_awaited = true;
    }
    // The root of the stall is a missing reporter none of whose sources is missing too (a
    // plant waiting on a stalled controller is not the one to fail over or abort on).
    if (!waits_on_awaited && !root) root = i;
    report += (report.empty() ? "" : "; ") + describe(i) + " has not reported it" +
              (from.empty() ? "" : " (it waits on the outputs of " + from + ")");
  }
  return root ? root : first;
}

// ---- faults ------------------------------------------------------------------------------------

std::string StepCoordinator::on_lost(std::size_t i, const std::string& reason, Time now,
                                     CoordinatorActions& out) {
  const std::string abort = lost(i, reason, now, out);
  fail_for(i, abort);
  return abort;
}

std::string StepCoordinator::lost(std::size_t i, const std::string& reason, Time now,
                                  CoordinatorActions& out) {
  RosterEntry& e = roster_.entries[i];
  if (!e.present || finished_) return "";  // already handled, swapped out, or the run is over
  const ExpectedParticipant& x = expected_[i];
  const StepIndex k = std::max<StepIndex>(current_, 0);
  const std::string who = describe(i);
  e.present = false;
  out.verdicts.push_back(i);  // one verdict per participant
  if (!e.active) {
    e.shadow = false;
    publish_roster(k, out);
    regrant_under_new_roster(k, out);
    record({{"step", k},
            {"kind", "standby_lost"},
            {"participant", x.name},
            {"detail", "standby " + who + " lost at step " + std::to_string(k) + ": " + reason +
                           "; the run goes on without it"}});
    maybe_advance(out);
    return "";
  }
  if (x.fault_policy == "failover" && driving_) {
    std::optional<std::size_t> standby;
    for (std::size_t j = 0; j < expected_.size(); ++j)
      if (j != i && roster_.entries[j].role == x.role && roster_.entries[j].present) {
        standby = j;
        break;
      }
    if (standby) {
      const std::size_t j = *standby;
      const std::string blob = hand_over(i, j, k, out);
      record({{"step", k},
              {"t", to_seconds(step_start(k, rules_.step_ns))},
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
      regrant_under_new_roster(k, out);
      maybe_advance(out);
      return "";
    }
  }
  if (x.fault_policy == "pause" && driving_) {
    paused_for_ = x.name;
    pause_since_ = now;
    publish_roster(k, out);
    record(
        {{"step", k},
         {"kind", "paused"},
         {"participant", x.name},
         {"detail", who + " lost at step " + std::to_string(k) + ": " + reason +
                        "; waiting up to " + std::to_string(rules_.pause_timeout.count() / 1000) +
                        " s for a replacement under the same name"}});
    return "";
  }
  e.present = true;  // still in the roster as it was: the run ends here
  return "participant " + who + " lost at step " + std::to_string(k) + ": " + reason;
}

// ---- swaps -------------------------------------------------------------------------------------

std::optional<std::size_t> StepCoordinator::active_of(const std::string& role) const {
  for (std::size_t i = 0; i < expected_.size(); ++i)
    if (roster_.entries[i].role == role && roster_.entries[i].active) return i;
  return std::nullopt;
}

std::string StepCoordinator::check_swap(const PendingSwap& s) const {
  auto to = index_.find(s.to);
  if (to == index_.end()) return "'" + s.to + "' is not a participant of this run";
  const RosterEntry& t = roster_.entries[to->second];
  if (t.role != s.role) {
    const bool role_exists =
        std::any_of(expected_.begin(), expected_.end(),
                    [&](const ExpectedParticipant& e) { return e.role == s.role; });
    if (!role_exists) {
      std::string roles;
      for (const auto& e : expected_)
        if (roles.find(" " + e.role + ",") == std::string::npos) roles += " " + e.role + ",";
      return "no role '" + s.role + "' in this run (roles:" + roles.substr(0, roles.size() - 1) +
             ")";
    }
    return "'" + s.to + "' is not an instance of role '" + s.role + "'";
  }
  if (!t.present) return "'" + s.to + "' is not present (lost)";
  if (t.active) return "'" + s.to + "' is already the active instance of role '" + s.role + "'";
  const auto from = active_of(s.role);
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

void StepCoordinator::reply(const PendingSwap& s, bool accepted, StepIndex step,
                            const std::string& why, CoordinatorActions& out) const {
  if (s.mode != "requested" || s.answered) return;
  SwapReply r;
  r.request_id = s.request_id;
  r.accepted = accepted;
  r.step = step;
  r.detail = why.substr(0, 1000);
  out.swap_replies.push_back(std::move(r));
}

void StepCoordinator::on_swap_request(const SwapRequest& r, CoordinatorActions& out) {
  PendingSwap s{r.at_step, r.role, r.to, r.strict, "requested", r.request_id};
  // The first step not granted yet (with a window of 1, the next one).
  const StepIndex boundary = std::max<StepIndex>(granted_end_ + 1, 1);
  if (r.at_time_ns >= 0) s.at_step = (r.at_time_ns + rules_.step_ns - 1) / rules_.step_ns;
  if (s.at_step < 0) s.at_step = boundary;
  std::string why;
  if (finished_ || !failure_.empty())
    why = "the run is over";
  else if (s.at_step < boundary && s.at_step > current_)
    // Inside the lookahead window: participants may be computing it already.
    why = "step " + std::to_string(s.at_step) + " is already granted (the run is at step " +
          std::to_string(current_) + ", granted through step " + std::to_string(granted_end_) + ")";
  else if (s.at_step < boundary)
    why = "step " + std::to_string(s.at_step) + " has already started (the run is at step " +
          std::to_string(current_) + ")";
  else if (s.at_step >= rules_.steps)
    why = "step " + std::to_string(s.at_step) + " is past the end of the run (" +
          std::to_string(rules_.steps) + " steps)";
  else
    why = check_swap(s);
  if (!why.empty()) {
    record({{"step", current_},
            {"kind", "swap_refused"},
            {"participant", r.to},
            {"role", r.role},
            {"detail", why}});
    reply(s, false, -1, why, out);
    return;
  }
  // A step past the next boundary may be minutes of wall time away: the asker learns now that
  // it is scheduled (detail kSwapScheduled). Should it be refused when its step comes (its
  // instance lost by then), that is a swap_refused event of the run.
  if (s.at_step > boundary) {
    reply(s, true, s.at_step, kSwapScheduled, out);
    s.answered = true;
  }
  swaps_.push_back(s);
}

void StepCoordinator::apply_swaps(StepIndex k, CoordinatorActions& out) {
  for (auto it = swaps_.begin(); it != swaps_.end();) {
    if (it->at_step > k) {
      ++it;
      continue;
    }
    const PendingSwap s = *it;
    it = swaps_.erase(it);
    const std::string why = check_swap(s);
    if (!why.empty()) {
      record({{"step", k},
              {"kind", "swap_refused"},
              {"participant", s.to},
              {"role", s.role},
              {"mode", s.mode},
              {"detail", why}});
      reply(s, false, -1, why, out);
      continue;
    }
    const std::size_t from = *active_of(s.role);
    const std::size_t to = index_.at(s.to);
    const bool exits = expected_[from].exit_after_swap;
    if (exits) roster_.entries[from].present = false;
    const bool same_service = expected_[from].service == expected_[to].service;
    const std::string blob = hand_over(from, to, k, out);
    record({{"step", k},
            {"t", to_seconds(step_start(k, rules_.step_ns))},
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
    reply(s, true, k, "applied at step " + std::to_string(k), out);
  }
}

std::string StepCoordinator::hand_over(std::size_t from, std::size_t to, StepIndex k,
                                       CoordinatorActions& out) {
  roster_.entries[from].active = false;
  roster_.entries[from].shadow = expected_[from].shadow;
  roster_.entries[to].active = true;
  roster_.entries[to].shadow = false;
  // Only an instance of the same service can import the outgoing one's state, and only the
  // state after step k - 1: a swap lands after every step before it is done (the outgoing
  // instance's done of k - 1 carries it); a failover inside a lookahead window may find the
  // lost instance's last done past k - 1, and then hands over nothing (a standby computed
  // every step itself).
  const std::string blob =
      expected_[from].service == expected_[to].service && state_step_[from] == k - 1
          ? state_[from]
          : std::string();
  handover_[to] = Handover{k, expected_[from].name, blob};
  publish_roster(k, out);
  return blob;
}

}  // namespace cosim::protocol
