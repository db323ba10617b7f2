#pragma once
// The timing of one direction of a delayed link: every frame leaves `delay` (plus a seeded
// uniform jitter) after it arrived, and never before the frame ahead of it, so the link keeps
// frame order as a real cable or switch does (a reordering link is the channels' business,
// plant_services/channels, not the network's). No sockets and no clock in it: the relay
// (frame_relay.hpp) gives it arrival times and asks what is due.
#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <vector>

namespace cosim::netns {

struct DelayedFrame {
  std::int64_t departure_ns = 0;
  std::vector<unsigned char> bytes;
};

class LinkDelayQueue {
 public:
  // delay_ns >= 0, jitter_ns >= 0: each frame waits delay + U[0, jitter].
  LinkDelayQueue(std::int64_t delay_ns, std::int64_t jitter_ns, std::uint64_t seed);

  // A frame that arrived at `arrival_ns`; returns its departure time.
  std::int64_t push(std::vector<unsigned char> bytes, std::int64_t arrival_ns);
  // The next frame if it is due at `now_ns`.
  std::optional<DelayedFrame> pop_due(std::int64_t now_ns);
  // When the next frame is due (nullopt when empty).
  std::optional<std::int64_t> next_departure() const;
  std::size_t size() const { return frames_.size(); }

 private:
  std::int64_t delay_ns_, jitter_ns_;
  std::mt19937_64 rng_;
  std::int64_t last_departure_ = INT64_MIN;
  std::deque<DelayedFrame> frames_;
};

}  // namespace cosim::netns
