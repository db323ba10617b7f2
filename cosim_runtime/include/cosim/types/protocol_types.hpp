#pragma once
// Plain value types of the lock-step protocol. The wire forms are in idl/cosim_protocol.idl;
// only the DDS backends see those. Field names match the IDL one to one.
#include <cstdint>
#include <string>
#include <vector>

#include "cosim/sim_time.hpp"

namespace cosim {

// Published once by the orchestrator (transient-local): everything a participant needs to
// configure itself, including the fully resolved scenario (all --set overrides applied), so a
// participant started by hand on another host needs only its name and the run id.
struct RunConfig {
  std::string run_id;
  std::string scenario_name;
  // The scenario file's own text, where it came from, and the --set overrides (one KEY=VALUE
  // per line): participants apply them exactly as the orchestrator did, so their errors name
  // the same places ("cmg_step.yaml:12:5", "--set plant.model").
  std::string scenario_yaml;
  SimTimeNs step_ns = 0;
  StepIndex steps = 0;  // steps 0..steps-1 are granted
  std::uint64_t seed = 0;
  std::string out_dir;  // where the recorder writes (on the recorder's host)
  std::string scenario_origin;
  std::string overrides;
  // Steps the orchestrator grants at once (protocol::CoordinatorRules::window). With more than
  // one, a participant reports done only every window / 2 steps and whenever it has done every
  // step granted to it (ParticipantRuntime::progress_locked): half the protocol messages of a
  // step go away, and nobody ever waits on a done that was not sent.
  std::int32_t window = 1;
  bool operator==(const RunConfig&) const = default;
};

enum class ParticipantState : std::uint8_t {
  joined = 0,    // created its entities, has the RunConfig
  ready = 1,     // every reader/writer it needs is matched: stepping may start
  finished = 2,  // saw the shutdown, flushed, exiting
  failed = 3,    // hit an error; detail says what
};

// A participant introduces itself (transient-local), and re-announces on every state change.
struct Announcement {
  std::string run_id;
  std::string name;
  std::string role;
  std::string service;
  std::int32_t pid = 0;
  std::string host;
  std::string vendor;  // "fast" | "cyclone"
  ParticipantState state = ParticipantState::joined;
  std::string detail;
  bool operator==(const Announcement&) const = default;
};

// The orchestrator's permission to execute step k. roster_version says which roster applies
// (a swap takes effect at a step boundary by bumping it). Re-sent until every done arrives, so
// a grant lost right after discovery does no harm: participants ignore duplicates.
struct StepGrant {
  StepIndex step = 0;
  SimTimeNs t_ns = 0;
  std::uint32_t roster_version = 0;
  // A swap or failover hands the outgoing instance's state to the incoming one in the
  // incoming's first grant: who it came from, and the blob (hex text, see state_blob.hpp).
  std::string handover_from;
  std::string handover;
  bool operator==(const StepGrant&) const = default;
};

enum class StepStatus : std::uint8_t { ok = 0, failed = 1 };

struct StepDone {
  StepIndex step = 0;
  std::string name;
  StepStatus status = StepStatus::ok;
  std::string detail;  // why, when failed
  // Members of a role that has standbys: the participant's internal state after the step
  // (hex text of a versioned blob; empty when the service exports none). The orchestrator
  // keeps the last one, so a swap or a failover can hand it over.
  std::string state;
  bool operator==(const StepDone&) const = default;
};

// Something a participant wants in the run's record (the manifest's events): an actuator limit
// that became active, a tendon wrapping switch, a domain violation it continued past, ...
struct ParticipantEvent {
  StepIndex step = 0;
  std::string name;    // participant
  std::string kind;    // e.g. "saturation", "wrapping", "domain_violation"
  std::string detail;  // with the values
  bool operator==(const ParticipantEvent&) const = default;
};

struct RosterEntry {
  std::string name;
  std::string role;
  bool active = true;   // the one instance of its role whose samples consumers take
  bool shadow = false;  // a standby that publishes, marked as shadow (recorded, not consumed)
  bool present = true;  // false once lost (a `pause` waits for a replacement)
  bool operator==(const RosterEntry&) const = default;
};

// Who is in the run and who is active for each role (transient-local; versioned).
struct Roster {
  std::uint32_t version = 0;
  StepIndex effective_step = 0;
  std::vector<RosterEntry> entries;
  bool operator==(const Roster&) const = default;
};

// `cosim swap` asks the running orchestrator to make `to` the active instance of `role`.
struct SwapRequest {
  std::string request_id;
  std::string role;
  std::string to;
  StepIndex at_step = -1;     // -1: the first step boundary after the request
  SimTimeNs at_time_ns = -1;  // -1: not given (else the first step starting at or after it)
  bool strict = false;        // refuse a swap whose state cannot be handed over
  bool operator==(const SwapRequest&) const = default;
};

// SwapReply::detail of a request accepted for a later step: not applied yet, scheduled.
inline constexpr const char* kSwapScheduled = "scheduled";

struct SwapReply {
  std::string request_id;
  bool accepted = false;
  StepIndex step = -1;  // first step under the new active instance
  std::string detail;   // why refused; kSwapScheduled when accepted for a later step
  bool operator==(const SwapReply&) const = default;
};

// draining: not the end yet. A participant failed at step last_step + 1 and the run aborts;
// everyone first completes the steps up to last_step (ParticipantStepper::drain), then the
// final Shutdown (aborted) follows.
enum class RunStatus : std::uint8_t { completed = 0, aborted = 1, draining = 2 };

struct Shutdown {
  RunStatus status = RunStatus::completed;
  StepIndex last_step = -1;  // last step every participant reported done
  std::string reason;
  bool operator==(const Shutdown&) const = default;
};

// What a participant's recorded outputs published since its last batch (record_batch.hpp):
// the recorder takes its samples from these instead of from the data topics, so a step costs
// one message per recorded participant and done interval rather than one per recorded port
// and step.
struct RecordBatch {
  std::string source;       // the participant that wrote the samples
  StepIndex last_step = 0;  // the step after whose update it was sent
  std::string entries;      // hex text: (port, XCDR1 sample) after each other
  bool operator==(const RecordBatch&) const = default;
};

}  // namespace cosim
