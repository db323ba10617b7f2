// TargetSchedule (law/target_schedule.hpp): set-points on the step grid, and the promise each
// one carries (the step of the next).
#include "target_schedule.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace cosim {
namespace {

constexpr SimTimeNs kStep = 5'000'000;  // 5 ms

TEST(TargetSchedule, EntriesFallOnTheirStepsAndPromiseTheNext) {
  const TargetSchedule s(
      {{0, {0.3, 0.4, 0.0}}, {1'500'000'000, {0.1, -0.2, 0.1}}, {3'000'000'000, {0.0, 0.0, 0.0}}},
      kStep);
  ASSERT_EQ(s.entries().size(), 3u);
  EXPECT_EQ(s.entries()[1].step, 300);
  EXPECT_EQ(s.entries()[2].step, 600);
  ASSERT_NE(s.at(300), nullptr);
  EXPECT_EQ(s.at(300)->id, 2);
  EXPECT_DOUBLE_EQ(s.at(300)->target.phi, -0.2);
  EXPECT_EQ(s.at(299), nullptr);
  EXPECT_EQ(s.next_after(0), 300);
  EXPECT_EQ(s.next_after(299), 300);
  EXPECT_EQ(s.next_after(300), 600);
  EXPECT_EQ(s.next_after(600), protocol::kNoMoreEvents);
}

TEST(TargetSchedule, ATimeBetweenStepsActsAtTheNextStepNeverEarly) {
  const TargetSchedule s({{12'000'000, {0.1, 0.1, 0.0}}}, kStep);  // 12 ms -> step 3 (15 ms)
  EXPECT_EQ(s.entries()[0].step, 3);
  EXPECT_EQ(s.next_after(0), 3);  // step 0 carries only this promise
}

TEST(TargetSchedule, RefusesWhatCannotBeAScheduleNamingTheEntry) {
  EXPECT_THROW(TargetSchedule({}, kStep), std::invalid_argument);
  EXPECT_THROW(TargetSchedule({{-1, {}}}, kStep), std::invalid_argument);
  try {
    TargetSchedule({{0, {}}, {0, {}}}, kStep);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("entry 1 is not later than entry 0"), std::string::npos);
  }
  try {
    TargetSchedule({{0, {}}, {2'000'000, {}}}, kStep);          // both on step 0... 2 ms -> step 1
    TargetSchedule({{1'000'000, {}}, {2'000'000, {}}}, kStep);  // both -> step 1
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("same step 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cosim
