#pragma once
// Plain value type of a channel's draw log (plant_services/channels): one sample per input
// sample of the channel, published at the step the sample was sent, so `SOURCE.draws.csv`
// audits every random draw of a run. Times are in seconds of simulated time.

// sampled_at  the instant the sample's value is of (t_k for an actuator; t_k - delay for a
//             sensor, which samples its input that long before the step)
// delay       the sample's whole transport delay: the fixed delay plus its jitter draw
// jitter      its random part alone
// arrival     sampled_at + delay, when the sample reaches the consumer
// lost        1 if the loss model dropped it (on_loss then says what the consumer sees)
// superseded  1 if a newer sample reached the consumer first (or at the same instant), so this
//             one never acted (newest wins)
// late        1 if its delay exceeded the channel's buffer, so it was dropped on arrival
#define COSIM_CHANNEL_DRAW_FIELDS(X) \
  X(sampled_at)                      \
  X(delay)                           \
  X(jitter)                          \
  X(arrival)                         \
  X(lost)                            \
  X(superseded)                      \
  X(late)

namespace cosim {

#define COSIM_DECLARE_DOUBLE_FIELD(name) double name = 0.0;

struct ChannelDraw {
  COSIM_CHANNEL_DRAW_FIELDS(COSIM_DECLARE_DOUBLE_FIELD)
  bool operator==(const ChannelDraw&) const = default;
};

#undef COSIM_DECLARE_DOUBLE_FIELD

}  // namespace cosim
