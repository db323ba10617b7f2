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
  auto v = step_version_.find(k);
  if (v == step_version_.end()) return nullptr;
  auto r = rosters_.find(v->second);
  return r == rosters_.end() ? nullptr : &r->second;
}

void ParticipantStepper::update_activity(StepIndex k) {
  const Roster* r = roster_for(k);
  if (!r) return;
  for (const auto& e : r->entries) {
    if (e.name != config_.name) continue;
    active_ = e.active;
    shadow_ = e.shadow;
    swapped_out_ = !e.present;
  }
}

std::optional<StepIndex> ParticipantStepper::republish_if_promoted(StepIndex k) {
  // Promoted at a step already computed as a standby: that step's outputs must count.
  const bool was_active = active_;
  update_activity(k);
  if (active_ && !was_active) return k;
  return std::nullopt;
}

StepperEffects ParticipantStepper::on_grant(const StepGrant& g) {
  StepperEffects fx;
  if (config_.dynamic_roster) {
    auto& v = step_version_[g.step];
    if (g.roster_version > v) v = g.roster_version;
    if (!g.handover.empty() && (!started_ || g.step >= next_step_))
      pending_import_[g.step] = g.handover;
    if (started_ && g.step < next_step_) fx.republish = republish_if_promoted(g.step);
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
  rosters_[r.version] = r;
  if (started_ && next_step_ > 0) fx.republish = republish_if_promoted(next_step_ - 1);
  return fx;
}

void ParticipantStepper::on_implied_grant(StepIndex k) {
  if (k > granted_) granted_ = k;
}

bool ParticipantStepper::done_due(StepIndex k) const {
  // With a lookahead window, a done every window / 2 steps keeps the orchestrator sliding it
  // ahead of us (done_every: the orchestrator ends its windows on those steps), and one at the
  // last step. Also one at the step of the latest explicit grant: that grant may end on another
  // step (step 0, granted alone; the step a replacement redoes), and a grant is then what we
  // wait for next, so nobody waits on a done never sent. Not at the end of an implied grant (a
  // sample of step k): that is where a consumer of a feedthrough chain always is, and a done
  // there would be a done per step. A done says every step up to its own is done. Roles with
  // standbys keep a done per step: it carries the state a swap or a failover hands over.
  if (config_.window <= 1 || config_.dynamic_roster) return true;
  return k == explicitly_granted_ || k + 1 >= config_.steps ||
         (k + 1) % done_every(config_.window) == 0;
}

StepAction ParticipantStepper::next(const StepInputs& inputs) {
  using Kind = StepAction::Kind;
  while (started_ && !failed_ && !swapped_out_ && next_step_ < config_.steps &&
         granted_ >= next_step_) {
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
    if (early) return {Kind::early_outputs, k + 1, ""};
  }
  return {};
}

void ParticipantStepper::done(const StepAction& a) {
  using Kind = StepAction::Kind;
  switch (a.kind) {
    case Kind::outputs:
      outputs_done_ = true;
      break;
    case Kind::update:
      updated_ = true;
      break;
    case Kind::early_outputs:
      early_published_ = a.step;
      break;
    case Kind::flush_records:
      records_flushed_ = true;
      break;
    case Kind::wait:
    case Kind::import_state:
    case Kind::report_done:
    case Kind::stop:
      break;
  }
}

}  // namespace cosim::protocol
