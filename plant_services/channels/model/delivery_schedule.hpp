#pragma once
// The fate of every sample a channel sends, decided before its value is known: when it was
// sampled, its delay (the fixed delay plus a jitter draw), when it arrives, whether the loss
// model drops it, whether it arrives too late for the channel's buffer, and whether a newer
// sample reaches the consumer first (so it never acts: newest wins).
//
// Timing, in integer nanoseconds of simulated time (so it is exact and deterministic):
//   actuator:  sampled_at_j = t_j           arrival_j = t_j + delay + jitter_j
//   sensor:    sampled_at_j = t_j - delay   arrival_j = t_j + jitter_j
// A sensor's fixed delay shifts the instant it samples its (continuous) input: without jitter
// the measurement of step k is x(t_k - delay), exactly. An actuator's shifts the instant a
// (piecewise-constant) command takes effect. Either way arrival = sampled_at + delay + jitter.
//
// A sample "arrives" unless it is late (delay + jitter > buffer: dropped by the receiver) or
// lost with on_loss: hold (nothing arrives; with on_loss: zero a zero value arrives in its
// place). It is superseded when a newer arriving sample's arrival is at or before its own. The
// draws of samples j+1 .. j + jitter_j / h are made ahead (they are independent of the values),
// so the log row of sample j is complete when sample j is sent.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "cosim/core/channel_settings.hpp"
#include "cosim/sim_time.hpp"
#include "jitter_sampler.hpp"
#include "loss_process.hpp"

namespace cosim {

struct SampleFate {
  StepIndex step = 0;
  SimTimeNs sampled_at_ns = 0;
  SimTimeNs jitter_ns = 0;
  SimTimeNs delay_ns = 0;  // fixed delay + jitter
  SimTimeNs arrival_ns = 0;
  bool lost = false;
  bool late = false;
  bool superseded = false;
  bool arrives = false;  // reaches the consumer (with its value, or zero: on_loss)
};

class DeliverySchedule {
 public:
  DeliverySchedule(const ChannelSettings& settings, ChannelKind kind, SimTimeNs step_ns,
                   std::uint64_t run_seed, const std::string& channel_name);
  // The fate of sample j; j = 0, 1, 2, ... in order (each at most once).
  SampleFate next();

 private:
  SampleFate draw(StepIndex j);  // without `superseded`

  ChannelSettings settings_;
  ChannelKind kind_;
  SimTimeNs step_ns_;
  std::optional<JitterSampler> jitter_;
  std::optional<LossProcess> loss_;
  std::deque<SampleFate> ahead_;  // drawn, not yet handed out; front is sample next_
  StepIndex next_ = 0;
};

}  // namespace cosim
