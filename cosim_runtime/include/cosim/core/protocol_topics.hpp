#pragma once
// Topic names and QoS of the lock-step protocol, shared by the orchestrator and participants.
#include <string>

#include "cosim/transport/transport.hpp"

namespace cosim::topics {

inline const std::string kRunConfig = "cosim/run_config";
// Each orchestrator announces itself here (pid, host) before it publishes anything else, so a
// second orchestrator for the same run id finds it and refuses to start.
inline const std::string kOrchestrator = "cosim/orchestrator";
inline const std::string kAnnouncement = "cosim/announcement";
// The orchestrator's liveliness toward participants, with the scenario's lease (faults.lease).
// Its sample carries the orchestrator's pid and host, so that a participant can probe the
// process before it believes a lapse (cosim/core/liveness.hpp).
inline const std::string kOrchestratorAlive = "cosim/orchestrator_alive";
// The orchestrator's answer to each participant process that announces itself (name, pid,
// host): state `ready` admitted, `failed` refused (detail: the name is held by another live
// process). A participant steps only once admitted.
inline const std::string kAdmission = "cosim/admission";
// Grants go to each participant on its own topic, so the orchestrator can leave out the ones
// whose grants are implied by their inputs (see StepRole in step_graph.hpp).
inline std::string grant(const std::string& participant) { return "cosim/grant/" + participant; }
inline const std::string kDone = "cosim/done";
inline const std::string kRoster = "cosim/roster";
inline const std::string kShutdown = "cosim/shutdown";
inline const std::string kEvent = "cosim/event";
inline const std::string kSwapRequest = "cosim/swap_request";
inline const std::string kSwapReply = "cosim/swap_reply";
// Each participant's liveliness, on a topic of its own so the orchestrator knows who was lost.
inline std::string alive(const std::string& participant) { return "cosim/alive/" + participant; }

// The topic of a participant's output port: "cosim/d/plant/state".
inline std::string data(const std::string& source, const std::string& port) {
  return "cosim/d/" + source + "/" + port;
}

// A participant's record batches (RecordBatch), for the recorder(s): "cosim/r/plant".
inline std::string record(const std::string& participant) { return "cosim/r/" + participant; }

// One partition per run: two runs on one host (or domain) never see each other's samples.
inline std::string partition(const std::string& run_id) { return "cosim_" + run_id; }

// Liveliness lease of the protocol writers. Nobody decides anything on these writers'
// liveliness any more: the orchestrator is watched on kOrchestratorAlive (faults.lease), the
// participants on alive(NAME) (faults.lease). It stays fixed because a participant creates its
// readers of these topics before it has the scenario, and a reader's requested lease must not be
// shorter than the writer's offered one (else DDS does not match them).
inline constexpr std::chrono::milliseconds kLease{1000};

// Late joiners get the configuration, announcements, roster and shutdown (transient-local).
inline TopicQos config_qos() { return {true, 1, kLease}; }
inline TopicQos orchestrator_qos() { return {true, 1, kLease}; }
inline TopicQos announcement_qos() { return {true, 64, kLease}; }
// Deep enough that a participant never misses a version it is granted under (a swap and a
// failover can follow each other within a step).
inline TopicQos roster_qos() { return {true, 64, kLease}; }
inline TopicQos shutdown_qos() { return {true, 1, kLease}; }
// Grants are volatile: a grant is re-sent until every done arrives, never replayed to a joiner.
inline TopicQos grant_qos() { return {false, 8, kLease}; }
inline TopicQos done_qos() { return {false, 256, kLease}; }
// Events are rare; reliable and deep so a burst is not lost.
inline TopicQos event_qos() { return {false, 256, kLease}; }
inline TopicQos swap_qos() { return {false, 16, kLease}; }
// Transient-local: an answer written before the participant's reader matched still reaches it.
// Deep enough for a roster's worth of answers (the roster is bounded to 256 entries).
inline TopicQos admission_qos() { return {true, 256, kLease}; }
// The scenario's lease (faults.lease): orchestrator and participant compute the same QoS.
inline TopicQos alive_qos(SimTimeNs lease_ns) {
  return {true, 1, std::chrono::milliseconds{lease_ns / 1'000'000}};
}
// Data is transient-local so that a sample written just before a reader matched still reaches it
// (the first samples after matching can otherwise be lost across vendors). Inside a lookahead
// window (at most kMaxWindow steps) a producer runs up to window + 1 steps ahead of a consumer,
// and a reliable writer must still hold every sample a reader has not acknowledged: deep enough
// for that many steps of kMaxSampleParts parts each (sample_header.hpp).
inline constexpr int kMaxWindow = 32;
inline TopicQos data_qos() {
  return {true, (kMaxWindow + 1) * static_cast<std::int32_t>(kMaxSampleParts),
          std::chrono::milliseconds{0}};
}

// Record batches are transient-local for the same reason as data. A participant sends one per
// done interval (and one when promoted republishes a step), and the lock step keeps it within
// a window of the recorder: a few batches in flight, far below this depth.
inline TopicQos record_qos() { return {true, 64, std::chrono::milliseconds{0}}; }

}  // namespace cosim::topics
