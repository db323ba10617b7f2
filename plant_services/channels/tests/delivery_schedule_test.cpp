// DeliverySchedule and ImpairedLink: exact timing of fixed (fractional) delays on both sides,
// newest-wins against a brute-force reference, late drops, replayed draws, and the consumer's
// view of a step (switch instants and values).
#include "delivery_schedule.hpp"

#include <gtest/gtest.h>

#include "impaired_link.hpp"

namespace cosim {
namespace {

constexpr SimTimeNs kH = 5'000'000;  // 5 ms

ChannelSettings fixed(SimTimeNs delay) {
  ChannelSettings c;
  c.delay_ns = delay;
  c.buffer_ns = 1024 * kH;
  return c;
}

TEST(DeliverySchedule, ActuatorSamplesArriveExactlyOneDelayAfterTheirStep) {
  DeliverySchedule s(fixed(12'500'000), ChannelKind::actuator, kH, 1, "actuator");
  for (StepIndex j = 0; j < 10; ++j) {
    const SampleFate f = s.next();
    EXPECT_EQ(f.step, j);
    EXPECT_EQ(f.sampled_at_ns, j * kH);
    EXPECT_EQ(f.arrival_ns, j * kH + 12'500'000);
    EXPECT_TRUE(f.arrives);
    EXPECT_FALSE(f.superseded || f.lost || f.late);
  }
}

TEST(DeliverySchedule, SensorSamplesTheirInputOneDelayBeforeTheStep) {
  DeliverySchedule s(fixed(7'000'000), ChannelKind::sensor, kH, 1, "sensor");
  for (StepIndex j = 0; j < 10; ++j) {
    const SampleFate f = s.next();
    EXPECT_EQ(f.sampled_at_ns, j * kH - 7'000'000);
    EXPECT_EQ(f.arrival_ns, j * kH);  // no jitter: on time for the step's reading
  }
}

// Newest wins: a sample is superseded iff a newer arriving sample arrives at or before it.
TEST(DeliverySchedule, SupersededMatchesABruteForceCheckUnderHeavyJitter) {
  ChannelSettings c = fixed(kH);
  c.jitter.kind = JitterKind::exponential;
  c.jitter.mean = 0.012;  // 2.4 steps on average: much reordering
  c.loss.kind = LossKind::bernoulli;
  c.loss.p = 0.1;
  c.buffer_ns = 20 * kH;  // some draws are late
  DeliverySchedule s(c, ChannelKind::actuator, kH, 9, "actuator");
  std::vector<SampleFate> f;
  for (int j = 0; j < 5000; ++j) f.push_back(s.next());
  int superseded = 0, late = 0;
  // An arriving sample is at most one buffer (20 steps) late, so only samples within 20 steps
  // can supersede it: check all but the last 20, whose superseders may lie past the end.
  for (std::size_t i = 0; i + 20 < f.size(); ++i) {
    bool expect = false;
    for (std::size_t k = i + 1; k < f.size() && f[i].arrives; ++k)
      if (f[k].arrives && f[k].arrival_ns <= f[i].arrival_ns) expect = true;
    ASSERT_EQ(f[i].superseded, expect) << "sample " << i;
    ASSERT_EQ(f[i].late, f[i].delay_ns > c.buffer_ns);
    ASSERT_EQ(f[i].arrives, !f[i].late && !f[i].lost);  // on_loss: hold
    superseded += f[i].superseded;
    late += f[i].late;
  }
  EXPECT_GT(superseded, 500);  // the test exercises the rule
  EXPECT_GT(late, 0);
}

TEST(DeliverySchedule, ReplayedDrawsGiveTheRecordedFates) {
  ChannelSettings c = fixed(2'500'000);
  c.replay_file = "draws.csv";
  c.replayed = {{0.0, false}, {0.004, false}, {0.0, true}, {0.001, false}};
  DeliverySchedule s(c, ChannelKind::actuator, kH, 1, "actuator");
  const SampleFate a = s.next(), b = s.next(), d = s.next(), e = s.next();
  EXPECT_EQ(a.arrival_ns, 2'500'000);
  EXPECT_EQ(b.arrival_ns, kH + 6'500'000);
  EXPECT_TRUE(d.lost);
  EXPECT_EQ(e.arrival_ns, 3 * kH + 3'500'000);
  EXPECT_FALSE(b.superseded);                  // sample 3 arrives after sample 1
  EXPECT_THROW(s.next(), std::runtime_error);  // the log has no row for step 4
}

TEST(ImpairedLink, AFractionalActuatorDelaySwitchesInsideTheStep) {
  // delay 1.5 h: the command of step j acts from t_j + 1.5 h, i.e. half-way through step j + 1.
  DeliverySchedule s(fixed(7'500'000), ChannelKind::actuator, kH, 1, "actuator");
  ImpairedLink<double> link;
  for (StepIndex k = 0; k < 6; ++k) {
    const double u = 10.0 + static_cast<double>(k);
    link.send(s.next(), u, u);
    const auto w = link.window(k * kH, kH);
    if (k == 0) {
      EXPECT_EQ(w.at_start, 10.0);  // the first command acts before it arrives
      EXPECT_TRUE(w.switches.empty());
    } else {
      EXPECT_EQ(w.at_start, k >= 2 ? 10.0 + static_cast<double>(k - 2) : 10.0);
      ASSERT_EQ(w.switches.size(), 1u) << k;
      EXPECT_EQ(w.switches[0].offset_ns, 2'500'000);
      EXPECT_EQ(w.switches[0].value, 10.0 + static_cast<double>(k - 1));
    }
  }
}

TEST(ImpairedLink, TheConsumerSeesExactlyTheSamplesThatAreNotSuperseded) {
  ChannelSettings c = fixed(0);
  c.jitter.kind = JitterKind::uniform;
  c.jitter.min = 0;
  c.jitter.max = 0.02;  // up to 4 steps: reordering
  DeliverySchedule s(c, ChannelKind::actuator, kH, 5, "actuator");
  ImpairedLink<double> link;
  std::vector<SampleFate> fates;
  std::vector<double> seen;
  for (StepIndex k = 0; k < 2000; ++k) {
    fates.push_back(s.next());
    link.send(fates.back(), static_cast<double>(k), static_cast<double>(k));
    const auto w = link.window(k * kH, kH);
    if (seen.empty() || seen.back() != w.at_start) seen.push_back(w.at_start);
    for (const auto& sw : w.switches) {
      ASSERT_GT(sw.offset_ns, 0);
      ASSERT_LT(sw.offset_ns, kH);
      seen.push_back(sw.value);
    }
  }
  std::vector<double> acting;  // samples that act, in order (all arrive: no loss, no late)
  for (const auto& f : fates)
    if (!f.superseded && f.arrival_ns < 2000 * kH) acting.push_back(static_cast<double>(f.step));
  // The first sample acts from the start (held before its arrival), then every acting sample.
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(std::vector<double>(seen.begin() + (seen.size() > acting.size() ? 1 : 0), seen.end()),
            acting);
}

TEST(ImpairedLink, ALostSampleUnderZeroDeliversZerosInItsPlace) {
  ChannelSettings c = fixed(0);
  c.loss.kind = LossKind::bernoulli;
  c.loss.p = 1.0;
  c.on_loss = OnLoss::zero;
  DeliverySchedule s(c, ChannelKind::sensor, kH, 1, "sensor");
  ImpairedLink<double> link;
  const SampleFate f = s.next();
  ASSERT_TRUE(f.lost && f.arrives);
  link.send(f, 3.0, 0.0);
  EXPECT_EQ(link.window(0, kH).at_start, 0.0);
}

}  // namespace
}  // namespace cosim
