#pragma once
// Event ports in lock step, as two pure rules (no DDS, no threads, no clock): what a consumer
// may conclude at step k from the samples of one writer it holds (EventTimeline), and what the
// writer must send so that it can (EventPromise). The runtime's EventInput / EventOutput
// (participant_runtime.hpp) wrap them; tests/protocol/event_timeline_test.cpp tests every rule.
//
// The rule: every sample of an event port carries its step s and a promise n > s, "my next
// sample on this port has a step >= n" (SampleHeader::next_step); a sample either carries a
// value or is promise-only. A writer's samples arrive in order (reliable DDS, one writer). So a
// consumer holding a sample with promise n knows everything the port carries at every step
// < n: the value at step k is the last value sent at a step <= k, or none before the first.
// Whether step k is settled does not depend on when samples arrive, only on which ones exist,
// so the values read at every step are the same on every vendor, placement and window.
//
// The cost: one sample per value, plus one promise-only sample per step only while the writer
// cannot promise further than the next step. A writer that knows when it can next change (a
// schedule, a planner waiting on its target input, a planning delay) sends nothing in between.
#include <cstdint>
#include <limits>
#include <optional>
#include <set>

#include "cosim/sim_time.hpp"

namespace cosim::protocol {

// A promise that nothing more ever comes.
inline constexpr StepIndex kNoMoreEvents = std::numeric_limits<StepIndex>::max();

class EventTimeline {
 public:
  enum class Added {
    accepted,
    broke_promise,  // its step is below what an earlier sample promised (ignored)
    bad_promise,    // next_step <= step (ignored)
  };
  // A sample of `step` promising `next_step`, with a value or not.
  Added add(StepIndex step, StepIndex next_step, bool has_value);

  // Whether the port's value at step k is settled (a held promise reaches past k).
  bool known(StepIndex k) const { return k < promised_; }
  // The step of the value that holds at k: the last value sent at a step <= k. Only meaningful
  // once known(k); nothing before the first value.
  std::optional<StepIndex> value_step(StepIndex k) const;
  // A value was sent at step k itself.
  bool changed_at(StepIndex k) const { return values_.count(k) != 0; }
  // The writer's latest promise (0 before any sample).
  StepIndex promised() const { return promised_; }
  // Forgets the values that no step >= k can read (all but the one holding at k).
  void drop_before(StepIndex k);
  // The steps of the values held (for the port's storage, kept in step with this).
  const std::set<StepIndex>& values() const { return values_; }

 private:
  StepIndex promised_ = 0;
  std::set<StepIndex> values_;  // steps with a value
};

// The writer's side: which samples it may send and when it must send a promise-only one.
class EventPromise {
 public:
  // Throws std::logic_error when a sample of `step` promising `next_step` would break the
  // promise already made (step < promised()) or promise nothing (next_step <= step).
  void check(StepIndex step, StepIndex next_step) const;
  void sent(StepIndex step, StepIndex next_step);
  // After outputs(k): true when no promise covers k yet, so a promise-only sample
  // {k, k + 1} must go out (consumers of step k would wait for it forever otherwise).
  bool needs_promise(StepIndex k) const { return promised_ <= k; }
  StepIndex promised() const { return promised_; }

 private:
  StepIndex promised_ = 0;
  StepIndex last_step_ = -1;
};

}  // namespace cosim::protocol
