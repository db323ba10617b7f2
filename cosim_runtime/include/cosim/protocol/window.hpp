#pragma once
// The lookahead window's one rule that both sides of the protocol share (StepCoordinator grants
// windows, ParticipantStepper reports dones).
#include "cosim/types/protocol_types.hpp"

namespace cosim::protocol {

// With a lookahead window of `window` steps, participants report a done every done_every()
// steps (at the steps k with (k + 1) % done_every == 0), and the orchestrator ends every
// window it grants on such a step (or on the last step). A window that ended elsewhere would
// leave the participants there with a done to report at every step (they wait for the next
// grant), and the window would slide one step per done and per grant: strict lock step with
// extra messages (measured: a done per step from the plant and the recorder, a grant per step
// to the sensor and the recorder).
inline StepIndex done_every(StepIndex window) { return window <= 1 ? 1 : window / 2; }

// The last step of the window that starts at `current` (the first step not done by everyone):
// at most `window` steps, cut back to a done step, never past `last_step`. It always holds at
// least done_every(window) steps, hence a done step (a window of 1 is one step, done every
// step; a wider one is at least 2 * done_every(window) before the cut).
inline StepIndex window_end(StepIndex current, StepIndex window, StepIndex last_step) {
  const StepIndex every = done_every(window);
  const StepIndex end = (current + window) / every * every - 1;
  return end < last_step ? end : last_step;
}

}  // namespace cosim::protocol
