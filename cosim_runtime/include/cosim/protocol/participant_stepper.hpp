#pragma once
// A participant's side of lock-step time as a pure state machine: no DDS, no threads, no clock.
// ParticipantRuntime (cosim/core/participant_runtime.hpp) feeds it the grants, rosters and
// implied grants it receives and asks it, whenever something arrived, what to do next; it
// answers with one action at a time (import a handed-over state, outputs(k), update(k), report
// done k, publish the early outputs of k + 1), which the runtime executes and confirms. Every
// rule is unit-tested without processes (tests/protocol/participant_stepper_test.cpp):
//
// - A participant starts at the step of the first explicit grant it sees (step 0 at the start
//   of a run, the step to redo for a replacement joining a paused run).
// - outputs(k) runs once step k is granted (explicitly, or implied by an input's sample of k)
//   and every feedthrough input of step k is there; update(k) once every input is there.
// - A participant without feedthrough inputs publishes its outputs of k + 1 right after
//   update(k) (they depend only on its state), unless its role has standbys: it learns whether
//   it is active at k + 1 only from grant k + 1.
// - Roles with standbys (a dynamic roster): step k runs only once the rosters that the grants
//   covering k name are here; the newest of them in effect at k (Roster::effective_step) says
//   whether this instance is active, a shadow, or swapped out (then it stops). A handover blob
//   in grant k is imported before outputs(k). Promoted from a step it already computed as a
//   standby (a failover inside a lookahead window), it republishes the outputs of every step
//   it computed from there.
// - Dones: every step, or with a lookahead window (RunConfig::window) every window / 2 steps
//   (done_every), at the step of its latest explicit grant, and at the last step; with or
//   without standbys.
// - Recorded outputs: a participant whose outputs a recorder records sends them in one batch
//   at each of those steps, whether or not it reports dones itself, before its done: the
//   recorder completes a step once it has every batch up to it (RecordBatch).
// - Draining (a participant failed at step f, Shutdown status draining, last_step f - 1): it
//   computes up to step f - 1 and no further, with a batch and a done there (or, already
//   past it, at the last step it completed), so that every window ends an aborted run's
//   recording at the same step as strict lock step.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "cosim/types/protocol_types.hpp"

namespace cosim::protocol {

// What the participant's input ports hold (the runtime answers from its ports).
class StepInputs {
 public:
  virtual ~StepInputs() = default;
  virtual bool feedthrough_ready(StepIndex k) const = 0;  // every feedthrough input has step k
  virtual bool all_ready(StepIndex k) const = 0;          // every input has step k
  virtual bool any_feedthrough() const = 0;               // some input is needed by outputs(k)
};

struct StepperConfig {
  std::string name;
  StepIndex steps = 0;
  std::int32_t window = 1;      // RunConfig::window
  bool reports_done = true;     // StepRole
  bool records = false;         // a recorder records some of its outputs (flush_records)
  bool dynamic_roster = false;  // the scenario has standbys
  bool multi_instance = false;  // this participant's role has several instances
  bool initially_active = true;
  bool initially_shadow = true;
};

struct StepAction {
  enum class Kind {
    wait,           // nothing to do until something arrives
    import_state,   // hand `blob` (hex, state_blob.hpp) to the service, before outputs(step)
    outputs,        // run outputs(step)
    update,         // run update(step), then drop the inputs through step
    flush_records,  // send the recorded samples written so far (before the done of `step`)
    report_done,    // send done `step`
    early_outputs,  // run outputs(step) (= k + 1) right after update(k)
    stop,           // the roster swapped this instance out: stop stepping
  };
  Kind kind = Kind::wait;
  StepIndex step = 0;
  std::string blob;
};

// Side effects of an event that the runtime carries out at once.
struct StepperEffects {
  std::optional<StepIndex> drop_inputs_through;  // a late start: older samples are not needed
  // Promoted from this step on, which it had already computed as a standby: send the outputs
  // of every step from here that it computed, unmarked (OutputPortBase::republish).
  std::optional<StepIndex> republish;
};

class ParticipantStepper {
 public:
  // How far back from where it is a standby can be promoted: a window (at most
  // topics::kMaxWindow steps, checked in participant_runtime.hpp) and one step.
  static constexpr StepIndex kMaxPromotionReach = 33;

  explicit ParticipantStepper(StepperConfig config);

  StepperEffects on_grant(const StepGrant& g);
  StepperEffects on_roster(const Roster& r);
  // A sample of step k from a producer with a feedthrough input proves grant k.
  void on_implied_grant(StepIndex k);
  // The run is aborting because a participant failed at step last + 1 (Shutdown, draining):
  // compute up to step `last` (not past it), with a records batch and a done at `last`; one
  // already past it sends its records and a done of the last step it completed.
  void drain(StepIndex last);
  // Whether a data sample of `step` is still of use (not of a step already done).
  bool wants_step(StepIndex step) const { return !started_ || step >= next_step_; }

  // The next thing to do, or wait/stop. Call again after confirming each action with done().
  StepAction next(const StepInputs& inputs);
  void done(const StepAction& a);
  // An action threw: nothing more runs.
  void fail() { failed_ = true; }

  bool started() const { return started_; }
  bool failed() const { return failed_; }
  bool swapped_out() const { return swapped_out_; }
  StepIndex next_step() const { return next_step_; }
  StepIndex granted() const { return granted_; }
  // This instance's role at the step being computed; stable addresses (output ports hold them).
  const bool* active_flag() const { return &active_; }
  const bool* shadow_flag() const { return &shadow_; }
  // The roster step k runs under (dynamic rosters), or nullptr while it has not arrived.
  const Roster* roster_for(StepIndex k) const;

 private:
  void update_activity(StepIndex k);                    // active_/shadow_/swapped_out_ for step k
  const RosterEntry* own_entry(const Roster& r) const;  // this instance's, or nullptr
  std::optional<StepIndex> promoted_from();
  void note_computed(StepIndex k);
  bool done_due(StepIndex k) const;

  static constexpr StepIndex kKeptGrantSteps = 256;

  StepperConfig config_;
  bool started_ = false;
  bool failed_ = false;
  StepIndex granted_ = -1;
  StepIndex explicitly_granted_ = -1;  // by a grant message, not by a sample
  StepIndex next_step_ = 0;
  StepIndex early_published_ = -1;  // outputs of this step already published after update(k-1)
  // Where step next_step_ is: its outputs done, updated, its done and early outputs handled.
  bool outputs_done_ = false;
  bool updated_ = false;
  bool done_handled_ = false;
  bool records_flushed_ = false;
  std::optional<StepIndex> drain_to_;  // drain(): the last step to compute
  StepIndex flushed_through_ = -1;     // the step of the last flush_records
  StepIndex reported_through_ = -1;    // the step of the last report_done
  bool active_ = true;
  bool shadow_ = true;
  bool swapped_out_ = false;
  std::map<std::uint32_t, Roster> rosters_;
  // grant k -> the newest roster version a grant of k named (it covers every step up to k)
  std::map<StepIndex, std::uint32_t> step_version_;
  std::map<StepIndex, std::string> pending_import_;  // grant k -> handover blob (hex)
  // The first of the steps computed as a standby since it last computed one as the active
  // instance (their outputs are held, see promoted_from).
  std::optional<StepIndex> held_from_;
  mutable StepIndex cached_step_ = -1;  // roster_for's last question and answer
  mutable const Roster* cached_roster_ = nullptr;
};

}  // namespace cosim::protocol
