#pragma once
#include <cstdint>
#include <string>

#include "cosim/sim_time.hpp"

namespace cosim {

// Every data sample carries the step it belongs to and the participant that wrote it, so a
// reader takes exactly the step it needs and a consumer can accept a role's samples only from
// the roster's active instance (shadow outputs of standbys are marked, and ignored by consumers).
//
// Sub-step samples: a writer may send several samples ("parts") for one step. Part 0 is the
// step's own sample, the value at t_step (offset_ns = 0); parts 1 .. parts-1 carry values at
// other instants, t_step + offset_ns, in increasing offset order. An actuator channel sends the
// command switches that fall inside a step (positive offsets), a plant the states that delayed
// sensors sample between steps (negative offsets). A reader has the step's sample only once it
// holds all `parts`, so the lock step stays exact. Almost every sample is a single part.
//
// Event ports (a plan, a target: types for which is_event_type() holds) carry a value only when
// it changes, and every sample promises when the next one can come: `next_step` says that this
// writer's next sample on the port has a step >= next_step (> step). A consumer therefore
// knows at step k, from the last sample it holds, whether a new value can still come for k;
// if not, it holds the last value. A sample that only extends the promise has `promise_only`
// set and no value (EventTimeline, cosim/protocol/event_timeline.hpp). Periodic ports leave
// both at 0 / false.
struct SampleHeader {
  StepIndex step = 0;
  std::string source;  // participant name, at most 63 characters on the wire
  bool shadow = false;
  SimTimeNs offset_ns = 0;
  std::uint16_t part = 0;
  std::uint16_t parts = 1;
  StepIndex next_step = 0;    // event ports only
  bool promise_only = false;  // event ports only
};

// The most parts one step's sample may have: 1 + 15 sub-step values. The data topics' history
// depth (protocol_topics.hpp) holds two steps of them, which is all the lock step lets a writer
// have in flight.
inline constexpr std::uint16_t kMaxSampleParts = 16;

// A value at t_k + offset_ns, inside (or before) step k: a sub-step part of a sample.
template <class T>
struct OffsetValue {
  SimTimeNs offset_ns = 0;
  T value{};
};

// A typed value stamped with its header: what data topics carry.
template <class T>
struct Stamped {
  SampleHeader header;
  T value;
};

}  // namespace cosim
