// Unit tests of DelayLine: exact shifts counted in steps, the hold of the first input while
// k < d, and the capacity error.
#include "delay_line.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace cosim {
namespace {

TEST(DelayLine, ZeroDelayIsDirectFeedthrough) {
  DelayLine<int> line(0, 0);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(line.push(100 + k), 100 + k);
}

// d = 4: y[k] = u[k-4] for k >= 4; y[k] = u[0] for k < 4.
TEST(DelayLine, FourStepDelayShiftsExactlyAndHoldsFirstInput) {
  DelayLine<double> line(4, 8);
  for (int k = 0; k < 20; ++k) {
    const double y = line.push(10.0 + k);
    const double expected = k < 4 ? 10.0 : 10.0 + (k - 4);
    EXPECT_EQ(y, expected) << "k = " << k;
  }
  EXPECT_EQ(line.delay_steps(), 4u);
  EXPECT_EQ(line.capacity(), 8u);
}

TEST(DelayLine, DelayEqualToCapacityIsAllowed) {
  DelayLine<int> line(3, 3);
  EXPECT_EQ(line.push(1), 1);
  EXPECT_EQ(line.push(2), 1);
  EXPECT_EQ(line.push(3), 1);
  EXPECT_EQ(line.push(4), 1);
  EXPECT_EQ(line.push(5), 2);
}

TEST(DelayLine, ResetStartsAgainAtStepZero) {
  DelayLine<int> line(2, 2);
  line.push(1);
  line.push(2);
  line.push(3);
  line.reset();
  EXPECT_EQ(line.push(7), 7);
  EXPECT_EQ(line.push(8), 7);
  EXPECT_EQ(line.push(9), 7);
  EXPECT_EQ(line.push(10), 8);
}

// Works with a value type without a default constructor.
struct NoDefault {
  explicit NoDefault(int v) : value(v) {}
  int value;
};

TEST(DelayLine, SupportsTypesWithoutDefaultConstructor) {
  DelayLine<NoDefault> line(1, 1);
  EXPECT_EQ(line.push(NoDefault(5)).value, 5);
  EXPECT_EQ(line.push(NoDefault(6)).value, 5);
  EXPECT_EQ(line.push(NoDefault(7)).value, 6);
}

TEST(DelayLine, DelayBeyondCapacityThrowsNamingBothNumbers) {
  try {
    DelayLine<int> line(5, 3);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg, "DelayLine: delay of 5 steps exceeds the capacity of 3 steps");
  }
}

}  // namespace
}  // namespace cosim
