// The paced mode's timing rule (step_pacer.hpp) with given times: releases at t0 + k h / factor,
// a step done after the next release is a miss, the worst lateness kept.
#include "cosim/orchestrator/step_pacer.hpp"

#include <gtest/gtest.h>

namespace cosim {
namespace {

using std::chrono::milliseconds;

TEST(StepPacer, ReleasesStepsAtKHOverTheFactor) {
  StepPacer real(1.0, 5'000'000);
  const auto t0 = StepPacer::Clock::time_point{} + std::chrono::seconds(100);
  real.start(t0);
  EXPECT_EQ(real.release_time(0), t0);
  EXPECT_EQ(real.release_time(200), t0 + std::chrono::seconds(1));
  StepPacer fast(4.0, 5'000'000);  // four times real time
  fast.start(t0);
  EXPECT_EQ(fast.release_time(200), t0 + milliseconds(250));
  StepPacer slow(0.5, 1'000'000);  // half real time
  slow.start(t0);
  EXPECT_EQ(slow.release_time(3), t0 + milliseconds(6));
}

TEST(StepPacer, AStepDoneAfterTheNextReleaseIsAMiss) {
  StepPacer p(1.0, 5'000'000);
  const auto t0 = StepPacer::Clock::time_point{};
  p.start(t0);
  p.step_done(0, t0 + milliseconds(5));  // exactly on time
  p.step_done(1, t0 + milliseconds(9));
  EXPECT_EQ(p.deadline_misses(), 0);
  p.step_done(2, t0 + milliseconds(17));  // due at 15 ms: 2 ms late
  p.step_done(3, t0 + milliseconds(21));  // due at 20 ms: 1 ms late
  EXPECT_EQ(p.deadline_misses(), 2);
  EXPECT_NEAR(p.worst_lateness_s(), 0.002, 1e-12);
  EXPECT_EQ(p.worst_step(), 2);
}

TEST(StepPacer, AFactorMustBePositive) {
  EXPECT_THROW(StepPacer(0.0, 5'000'000), std::invalid_argument);
  EXPECT_THROW(StepPacer(-1.0, 5'000'000), std::invalid_argument);
  EXPECT_THROW(StepPacer(1.0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace cosim
