#include "cosim/protocol/participant_stepper.hpp"

#include <algorithm>

#include "cosim/protocol/window.hpp"

namespace cosim::protocol {

ParticipantStepper::ParticipantStepper(StepperConfig config) : config_(std::move(config)) {
  if (config_.dynamic_roster) {
    active_ = config_.initially_active;
    shadow_ = config_.initially_shadow;
  }
}

const Roster* ParticipantStepper::roster_for(StepIndex k) const {
  // The grants that cover step k (every grant at or after it) name the newest roster version
  // that can apply to k. Rosters take effect at their effective_step, which only grows with the
  // version (StepCoordinator: a swap lands once every step before it is done, a failover at the
  // first step not done by everyone), so k runs under the newest of those versions that is in
  // effect at k. Every version down to that one must be here: one not here yet might be it.
  // Asked for the same step by every input, many times a step: the last answer is kept until
  // a grant or a roster arrives.
  if (k == cached_step_) return cached_roster_;
  const Roster* found = nullptr;
  auto g = step_version_.lower_bound(k);
  std::uint32_t newest = 0;
  for (; g != step_version_.end(); ++g) newest = std::max(newest, g->second);
  for (std::uint32_t v = newest; v > 0; --v) {
    auto r = rosters_.find(v);
    if (r == rosters_.end()) break;
    if (r->second.effective_step <= k) {
      found = &r->second;
      break;
    }
  }
  cached_step_ = k;
  cached_roster_ = found;
  return found;
}

void ParticipantStepper::update_activity(StepIndex k) {
  const Roster* r = roster_for(k);
  const RosterEntry* e = r ? own_entry(*r) : nullptr;
  if (!e) return;
  active_ = e->active;
  shadow_ = e->shadow;
  swapped_out_ = !e->present;
}

StepperEffects ParticipantStepper::on_grant(const StepGrant& g) {
  StepperEffects fx;
  cached_step_ = -1;
  if (config_.dynamic_roster) {
    auto& v = step_version_[g.step];
    if (g.roster_version > v) v = g.roster_version;
    if (!g.handover.empty() && (!started_ || g.step >= next_step_))
      pending_import_[g.step] = g.handover;
    fx.republish = promoted_from();
  }
  if (!started_) {
    // The first explicit grant says where this participant starts: step 0 at the start of a
    // run, the current step for a replacement that joins a paused run.
    started_ = true;
    next_step_ = g.step;
    if (g.step > 0) fx.drop_inputs_through = g.step - 1;
  }
  if (g.step > granted_) granted_ = g.step;
  if (g.step > explicitly_granted_) explicitly_granted_ = g.step;
  return fx;
}

StepperEffects ParticipantStepper::on_roster(const Roster& r) {
  StepperEffects fx;
  cached_step_ = -1;
  rosters_[r.version] = r;
  fx.republish = promoted_from();
  return fx;
}

const RosterEntry* ParticipantStepper::own_entry(const Roster& r) const {
  for (const auto& e : r.entries)
    if (e.name == config_.name) return &e;
  return nullptr;
}

std::optional<StepIndex> ParticipantStepper::promoted_from() {
  // Steps it computed as a standby (held_from_ on) that a roster now makes it active at must
  // count: their outputs go out again, unmarked. A swap lands where nobody has computed yet
  // (nothing to send); a failover lands at the first step not done by everyone, and inside a
  // lookahead window a standby may have computed several steps past it. The roster and the
  // grants naming it may come in either order: asked again after each.
  if (!held_from_) return std::nullopt;
  const StepIndex last = outputs_done_ ? next_step_ : next_step_ - 1;
  // A standby is at most a window past the first step not done by everyone, where a failover
  // lands (and output ports hold no more than that): older steps cannot be promoted.
  const StepIndex first = std::max(*held_from_, next_step_ - 2 * kMaxPromotionReach);
  for (StepIndex h = first; h <= last; ++h) {
    const Roster* r = roster_for(h);
    const RosterEntry* e = r ? own_entry(*r) : nullptr;
    if (e && e->active && e->present) {
      held_from_.reset();
      return h;
    }
  }
  return std::nullopt;
}

void ParticipantStepper::on_implied_grant(StepIndex k) {
  if (k > granted_) granted_ = k;
}

void ParticipantStepper::drain(StepIndex last) {
  if (!drain_to_ || last < *drain_to_) drain_to_ = last;
}

bool ParticipantStepper::done_due(StepIndex k) const {
  // With a lookahead window, a done every window / 2 steps keeps the orchestrator sliding it
  // ahead of us (done_every: the orchestrator ends its windows on those steps), and one at the
  // last step. Also one at the step of the latest explicit grant: that grant may end on another
  // step (step 0, granted alone; the step a replacement redoes), and a grant is then what we
  // wait for next, so nobody waits on a done never sent. Not at the end of an implied grant (a
  // sample of step k): that is where a consumer of a feedthrough chain always is, and a done
  // there would be a done per step. A done says every step up to its own is done. With
  // standbys too: a swap lands only after a window cut at the step before it, where everyone
  // reports (its done carries the outgoing instance's state), and a failover hands over only a
  // state of the step before the one it lands on (StepCoordinator::hand_over).
  if (config_.window <= 1) return true;
  return k == explicitly_granted_ || (drain_to_ && k == *drain_to_) || k + 1 >= config_.steps ||
         (k + 1) % done_every(config_.window) == 0;
}

StepAction ParticipantStepper::next(const StepInputs& inputs) {
  using Kind = StepAction::Kind;
  while (started_ && !failed_ && !swapped_out_ && next_step_ < config_.steps &&
         granted_ >= next_step_ && (!drain_to_ || next_step_ <= *drain_to_)) {
    const StepIndex k = next_step_;
    if (config_.dynamic_roster) {
      if (!roster_for(k)) return {};  // its grant's roster version has not arrived yet
      update_activity(k);
      if (swapped_out_) return {Kind::stop, k, ""};
      std::optional<std::string> blob;
      auto imp = pending_import_.find(k);
      if (imp != pending_import_.end() && !outputs_done_ && early_published_ != k)
        blob = imp->second;
      pending_import_.erase(pending_import_.begin(), pending_import_.upper_bound(k));
      if (blob) return {Kind::import_state, k, *blob};
    }
    if (!outputs_done_) {
      if (!inputs.feedthrough_ready(k)) return {};
      if (early_published_ != k) return {Kind::outputs, k, ""};
      outputs_done_ = true;
    }
    if (!updated_) {
      if (!inputs.all_ready(k)) return {};
      return {Kind::update, k, ""};
    }
    if (!done_handled_) {
      if (config_.records && !records_flushed_ && done_due(k)) return {Kind::flush_records, k, ""};
      done_handled_ = true;
      if (config_.reports_done && done_due(k)) return {Kind::report_done, k, ""};
    }
    // An instance of a role with standbys learns whether it is active at k+1 only from grant
    // k+1, so it cannot publish early.
    const bool may_publish_early = !(config_.dynamic_roster && config_.multi_instance);
    const bool early = !inputs.any_feedthrough() && may_publish_early && k + 1 < config_.steps;
    next_step_ = k + 1;
    outputs_done_ = updated_ = done_handled_ = records_flushed_ = false;
    // Grants of steps long done are never looked up again (roster_for asks for the steps being
    // computed; a window is at most topics::kMaxWindow steps).
    if (!step_version_.empty() && step_version_.begin()->first + kKeptGrantSteps < next_step_) {
      step_version_.erase(step_version_.begin(),
                          step_version_.lower_bound(next_step_ - kKeptGrantSteps));
      cached_step_ = -1;
    }
    if (early) return {Kind::early_outputs, k + 1, ""};
  }
  if (drain_to_ && started_ && !failed_ && !swapped_out_ && next_step_ > *drain_to_) {
    // Past the drain's last step before the drain came (inside a window): what it completed
    // goes out now, since no done_due step comes any more.
    const StepIndex last = next_step_ - 1;
    if (config_.records && flushed_through_ < last) return {Kind::flush_records, last, ""};
    if (config_.reports_done && reported_through_ < last) return {Kind::report_done, last, ""};
  }
  return {};
}

void ParticipantStepper::note_computed(StepIndex k) {
  // Output ports hold what a standby computes (OutputPortBase::republish) and drop it once
  // the instance computes a step as the active one: a roster never reaches back past that.
  if (!config_.dynamic_roster) return;
  if (active_)
    held_from_.reset();
  else if (!held_from_)
    held_from_ = k;
}

void ParticipantStepper::done(const StepAction& a) {
  using Kind = StepAction::Kind;
  switch (a.kind) {
    case Kind::outputs:
      outputs_done_ = true;
      note_computed(a.step);
      break;
    case Kind::update:
      updated_ = true;
      break;
    case Kind::early_outputs:
      early_published_ = a.step;
      note_computed(a.step);
      break;
    case Kind::flush_records:
      records_flushed_ = true;
      flushed_through_ = std::max(flushed_through_, a.step);
      break;
    case Kind::report_done:
      reported_through_ = std::max(reported_through_, a.step);
      break;
    case Kind::wait:
    case Kind::import_state:
    case Kind::stop:
      break;
  }
}

}  // namespace cosim::protocol
