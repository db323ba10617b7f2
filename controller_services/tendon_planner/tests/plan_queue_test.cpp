// PlanQueue (law/plan_queue.hpp): when the planner process sends each plan, and what it can
// promise its event port in between (issue 18's planning delay).
#include "plan_queue.hpp"

#include <gtest/gtest.h>

namespace cosim {
namespace {

TEST(PlanQueue, WithoutADelayAPlanGoesOutAtTheStepOfItsRequest) {
  PlanQueue<int> q(0);
  EXPECT_EQ(q.add(0, 1), 0);
  ASSERT_TRUE(q.due(0));
  EXPECT_EQ(q.take(), 1);
  // No target input: nothing more ever comes.
  EXPECT_EQ(q.quiet_until(0, protocol::kNoMoreEvents), protocol::kNoMoreEvents);
}

TEST(PlanQueue, ADelayHoldsThePlanBackAndThePromiseCoversTheWait) {
  PlanQueue<int> q(10);  // 50 ms at 5 ms steps
  EXPECT_EQ(q.add(0, 1), 10);
  EXPECT_FALSE(q.due(0));
  EXPECT_EQ(q.quiet_until(0, 300), 10);  // the plan, before the next target at 300
  ASSERT_TRUE(q.due(10));
  EXPECT_EQ(q.take(), 1);
  EXPECT_EQ(q.quiet_until(10, 300), 300);  // then quiet until the target can change
}

TEST(PlanQueue, PlansGoOutInRequestOrder) {
  PlanQueue<int> q(4);
  q.add(0, 1);
  q.add(2, 2);                        // a second target before the first plan is out
  EXPECT_EQ(q.quiet_until(0, 2), 2);  // the target input can change at 2
  EXPECT_TRUE(q.due(4));
  EXPECT_EQ(q.take(), 1);
  EXPECT_EQ(q.quiet_until(4, protocol::kNoMoreEvents), 6);
  EXPECT_TRUE(q.due(6));
  EXPECT_EQ(q.take(), 2);
}

TEST(PlanQueue, APromiseIsAlwaysPastTheStepItIsMadeAt) {
  PlanQueue<int> q(0);
  EXPECT_EQ(q.quiet_until(7, 7), 8);  // a target input that promised only this step
  EXPECT_THROW(PlanQueue<int>(-1), std::invalid_argument);
}

}  // namespace
}  // namespace cosim
