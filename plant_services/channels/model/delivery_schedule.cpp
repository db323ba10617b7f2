#include "delivery_schedule.hpp"

#include <cmath>
#include <stdexcept>

#include "channel_rng.hpp"

namespace cosim {

DeliverySchedule::DeliverySchedule(const ChannelSettings& settings, ChannelKind kind,
                                   SimTimeNs step_ns, std::uint64_t run_seed,
                                   const std::string& channel_name)
    : settings_(settings), kind_(kind), step_ns_(step_ns) {
  if (step_ns <= 0) throw std::invalid_argument("DeliverySchedule: step must be > 0");
  if (settings_.replay_file.empty()) {
    jitter_.emplace(settings_.jitter, channel_stream(run_seed, channel_name, "jitter"));
    loss_.emplace(settings_.loss, channel_stream(run_seed, channel_name, "loss"));
  }
}

SampleFate DeliverySchedule::draw(StepIndex j) {
  SampleFate f;
  f.step = j;
  if (jitter_) {
    f.jitter_ns = std::llround(jitter_->draw() * 1e9);
    f.lost = loss_->lose();
  } else {
    if (j >= static_cast<StepIndex>(settings_.replayed.size()))
      throw std::runtime_error("replayed draws file '" + settings_.replay_file +
                               "' has no row for step " + std::to_string(j));
    const ReplayedDraw& r = settings_.replayed[static_cast<std::size_t>(j)];
    f.jitter_ns = std::llround(r.jitter * 1e9);
    f.lost = r.lost;
  }
  const SimTimeNs t = j * step_ns_;
  f.delay_ns = settings_.delay_ns + f.jitter_ns;
  f.sampled_at_ns = kind_ == ChannelKind::actuator ? t : t - settings_.delay_ns;
  f.arrival_ns = f.sampled_at_ns + f.delay_ns;
  f.late = f.delay_ns > settings_.buffer_ns;
  f.arrives = !f.late && (!f.lost || settings_.on_loss == OnLoss::zero);
  return f;
}

SampleFate DeliverySchedule::next() {
  if (ahead_.empty()) ahead_.push_back(draw(next_));
  SampleFate f = ahead_.front();
  ahead_.pop_front();
  if (f.arrives) {
    // A newer sample j' can arrive by arrival_j only if it was sent by then: t_j' <= arrival_j
    // - (fixed part of its own arrival), i.e. j' - j <= jitter_j / h.
    const StepIndex last = f.step + f.jitter_ns / step_ns_;
    for (StepIndex j = f.step + 1; j <= last && !f.superseded; ++j) {
      const std::size_t i = static_cast<std::size_t>(j - f.step - 1);
      while (ahead_.size() <= i)
        ahead_.push_back(draw(f.step + 1 + static_cast<StepIndex>(ahead_.size())));
      const SampleFate& newer = ahead_[i];
      if (newer.arrives && newer.arrival_ns <= f.arrival_ns) f.superseded = true;
    }
  }
  ++next_;
  return f;
}

}  // namespace cosim
