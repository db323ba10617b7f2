// The event-port rule of the protocol core (cosim/protocol/event_timeline.hpp): what a consumer
// concludes at step k from one writer's samples, and what the writer must send.
#include "cosim/protocol/event_timeline.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace cosim::protocol {
namespace {

TEST(EventTimeline, NothingIsKnownBeforeTheFirstSample) {
  EventTimeline t;
  EXPECT_FALSE(t.known(0));
  EXPECT_EQ(t.promised(), 0);
}

TEST(EventTimeline, AValueHoldsUntilTheNextOneAndThePromiseSettlesTheStepsBetween) {
  EventTimeline t;
  ASSERT_EQ(t.add(0, 300, true), EventTimeline::Added::accepted);  // a schedule: next at 300
  for (StepIndex k : {0, 1, 150, 299}) {
    EXPECT_TRUE(t.known(k)) << k;
    EXPECT_EQ(t.value_step(k), 0) << k;
  }
  EXPECT_TRUE(t.changed_at(0));
  EXPECT_FALSE(t.changed_at(1));
  EXPECT_FALSE(t.known(300));  // the promised step itself may carry a value
  ASSERT_EQ(t.add(300, kNoMoreEvents, true), EventTimeline::Added::accepted);
  EXPECT_TRUE(t.known(300));
  EXPECT_TRUE(t.known(1'000'000));
  EXPECT_EQ(t.value_step(299), 0);
  EXPECT_EQ(t.value_step(300), 300);
  EXPECT_EQ(t.value_step(1'000'000), 300);
}

TEST(EventTimeline, APromiseOnlySampleSettlesStepsWithoutAValue) {
  EventTimeline t;
  // A planner with a 20-step planning delay: nothing before step 20, then the plan.
  ASSERT_EQ(t.add(0, 20, false), EventTimeline::Added::accepted);
  EXPECT_TRUE(t.known(19));
  EXPECT_FALSE(t.value_step(19).has_value());  // the consumer holds what it had (nothing)
  EXPECT_FALSE(t.changed_at(0));
  ASSERT_EQ(t.add(20, 21, true), EventTimeline::Added::accepted);
  EXPECT_EQ(t.value_step(20), 20);
  // A writer that cannot see ahead: one promise-only sample per step.
  ASSERT_EQ(t.add(21, 22, false), EventTimeline::Added::accepted);
  EXPECT_TRUE(t.known(21));
  EXPECT_FALSE(t.known(22));
  EXPECT_EQ(t.value_step(21), 20);
}

TEST(EventTimeline, ASampleBelowAPromiseOrPromisingNothingIsRefused) {
  EventTimeline t;
  ASSERT_EQ(t.add(0, 10, true), EventTimeline::Added::accepted);
  EXPECT_EQ(t.add(5, 12, true), EventTimeline::Added::broke_promise);
  EXPECT_EQ(t.value_step(9), 0);  // ignored: steps 0..9 stay as they were settled
  EXPECT_EQ(t.add(10, 10, true), EventTimeline::Added::bad_promise);
  EXPECT_FALSE(t.known(10));
}

TEST(EventTimeline, DroppingKeepsTheValueThatStillHolds) {
  EventTimeline t;
  t.add(0, 3, true);
  t.add(3, 7, true);
  t.add(7, kNoMoreEvents, true);
  t.drop_before(5);  // step 5 reads the value of step 3
  EXPECT_EQ(t.values().size(), 2u);
  EXPECT_EQ(t.value_step(5), 3);
  EXPECT_EQ(t.value_step(8), 7);
  t.drop_before(100);
  EXPECT_EQ(t.values().size(), 1u);
  EXPECT_EQ(t.value_step(100), 7);
}

TEST(EventTimeline, WhatIsSettledDoesNotDependOnWhenSamplesArrive) {
  // The same samples, read after each arrival or all at once, give the same value per step:
  // the determinism the recordings rely on.
  const struct {
    StepIndex step, next;
    bool value;
  } samples[] = {{0, 4, true}, {4, 5, false}, {5, 9, true}, {9, kNoMoreEvents, false}};
  EventTimeline late;
  for (const auto& s : samples) late.add(s.step, s.next, s.value);
  EventTimeline early;
  for (const auto& s : samples) {
    early.add(s.step, s.next, s.value);
    for (StepIndex k = 0; k < 12; ++k) {
      if (early.known(k)) {
        EXPECT_EQ(early.value_step(k), late.value_step(k)) << k;
      }
    }
  }
}

TEST(EventPromise, APromiseOnlySampleIsNeededExactlyWhenNothingCoversTheStep) {
  EventPromise p;
  EXPECT_TRUE(p.needs_promise(0));  // a fresh port must say something at step 0
  p.sent(0, 5);
  for (StepIndex k = 0; k < 5; ++k) EXPECT_FALSE(p.needs_promise(k)) << k;
  EXPECT_TRUE(p.needs_promise(5));
  p.sent(5, 6);
  EXPECT_TRUE(p.needs_promise(6));
}

TEST(EventPromise, RefusesToBreakAPromise) {
  EventPromise p;
  p.sent(0, 5);
  EXPECT_THROW(p.check(3, 8), std::logic_error);
  EXPECT_THROW(p.check(5, 5), std::logic_error);
  EXPECT_NO_THROW(p.check(5, 6));
  p.sent(5, 6);
  EXPECT_THROW(p.sent(5, 7), std::logic_error);
}

}  // namespace
}  // namespace cosim::protocol
