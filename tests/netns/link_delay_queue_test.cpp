// The delay element's timing (deploy/netns/netdelay/link_delay_queue.hpp), alone: departure =
// arrival + delay (+ seeded jitter), order kept, nothing leaves early.
#include "link_delay_queue.hpp"

#include <gtest/gtest.h>

namespace cosim::netns {
namespace {

std::vector<unsigned char> frame(unsigned char tag) { return {tag, 0, 1, 2}; }

TEST(LinkDelayQueue, AFrameLeavesExactlyTheDelayAfterItArrived) {
  LinkDelayQueue q(5'000'000, 0, 1);
  EXPECT_EQ(q.push(frame(1), 100), 5'000'100);
  EXPECT_EQ(q.push(frame(2), 200), 5'000'200);
  EXPECT_FALSE(q.pop_due(5'000'099).has_value());  // never early
  const auto a = q.pop_due(5'000'100);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->bytes, frame(1));
  EXPECT_EQ(q.next_departure(), 5'000'200);
  EXPECT_EQ(q.pop_due(9'000'000)->bytes, frame(2));
  EXPECT_EQ(q.size(), 0u);
  EXPECT_FALSE(q.next_departure().has_value());
}

TEST(LinkDelayQueue, JitterIsBoundedSeededAndKeepsFrameOrder) {
  LinkDelayQueue a(1'000'000, 3'000'000, 7), b(1'000'000, 3'000'000, 7), c(1'000'000, 3'000'000, 8);
  std::int64_t last = 0;
  bool differs = false;
  for (int i = 0; i < 2000; ++i) {
    const std::int64_t t = i * 10'000;  // a frame every 10 us: jitter would reorder them
    const std::int64_t d = a.push(frame(static_cast<unsigned char>(i)), t);
    EXPECT_EQ(d, b.push(frame(0), t)) << "same seed, same departures";
    differs |= d != c.push(frame(0), t);
    EXPECT_GE(d, t + 1'000'000);
    EXPECT_GE(d, last) << "order kept";
    last = d;
  }
  EXPECT_TRUE(differs) << "another seed, other departures";
  // Taken out in arrival order.
  for (int i = 0; i < 2000; ++i) {
    const auto f = a.pop_due(INT64_MAX);
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->bytes.front(), static_cast<unsigned char>(i));
  }
}

TEST(LinkDelayQueue, ANegativeDelayIsRefused) {
  EXPECT_THROW(LinkDelayQueue(-1, 0, 1), std::invalid_argument);
  EXPECT_THROW(LinkDelayQueue(0, -1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace cosim::netns
