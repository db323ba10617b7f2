#include "link_delay_queue.hpp"

#include <algorithm>
#include <stdexcept>

namespace cosim::netns {

LinkDelayQueue::LinkDelayQueue(std::int64_t delay_ns, std::int64_t jitter_ns, std::uint64_t seed)
    : delay_ns_(delay_ns), jitter_ns_(jitter_ns), rng_(seed) {
  if (delay_ns < 0 || jitter_ns < 0)
    throw std::invalid_argument("link delay and jitter must be >= 0");
}

std::int64_t LinkDelayQueue::push(std::vector<unsigned char> bytes, std::int64_t arrival_ns) {
  std::int64_t wait = delay_ns_;
  if (jitter_ns_ > 0) wait += std::uniform_int_distribution<std::int64_t>(0, jitter_ns_)(rng_);
  const std::int64_t departure = std::max(arrival_ns + wait, last_departure_);
  last_departure_ = departure;
  frames_.push_back({departure, std::move(bytes)});
  return departure;
}

std::optional<DelayedFrame> LinkDelayQueue::pop_due(std::int64_t now_ns) {
  if (frames_.empty() || frames_.front().departure_ns > now_ns) return std::nullopt;
  DelayedFrame f = std::move(frames_.front());
  frames_.pop_front();
  return f;
}

std::optional<std::int64_t> LinkDelayQueue::next_departure() const {
  if (frames_.empty()) return std::nullopt;
  return frames_.front().departure_ns;
}

}  // namespace cosim::netns
