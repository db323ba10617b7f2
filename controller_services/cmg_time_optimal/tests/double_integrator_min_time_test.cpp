// Unit tests of the double-integrator time-optimal formulas used as the theoretical minimum.
#include "double_integrator_min_time.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cosim {
namespace {

// From rest at p: accelerate half-way, decelerate half-way: t = 2 sqrt(p / a).
TEST(DoubleIntegrator, MinTimeFromRest) {
  EXPECT_DOUBLE_EQ(double_integrator_min_time(4.0, 0.0, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(double_integrator_min_time(-4.0, 0.0, 1.0), 4.0);
  EXPECT_EQ(double_integrator_min_time(0.0, 0.0, 1.0), 0.0);
}

// On the switching curve p = -v|v|/(2a): a single braking arc of |v|/a.
TEST(DoubleIntegrator, MinTimeOnTheSwitchingCurve) {
  EXPECT_DOUBLE_EQ(double_integrator_min_time(2.0, -2.0, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(double_integrator_min_time(-2.0, 2.0, 1.0), 2.0);
}

// Moving away from the origin: p = 0, v = b gives (1 + sqrt 2) b / a (section IV-C formula).
TEST(DoubleIntegrator, MinTimeMovingAway) {
  EXPECT_NEAR(double_integrator_min_time(0.0, 1.0, 1.0), 1.0 + std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(double_integrator_min_time(0.0, -1.0, 1.0), 1.0 + std::sqrt(2.0), 1e-15);
}

TEST(DoubleIntegrator, OptimalPositionEndsAtTheOrigin) {
  const double t = double_integrator_min_time(3.0, 1.0, 2.0);
  EXPECT_NEAR(double_integrator_optimal_position(3.0, 1.0, 2.0, t), 0.0, 1e-14);
  EXPECT_EQ(double_integrator_optimal_position(3.0, 1.0, 2.0, t + 5.0), 0.0);
  EXPECT_EQ(double_integrator_optimal_position(3.0, 1.0, 2.0, 0.0), 3.0);
}

// From rest at p: the final braking arc is p = a tau^2 / 2, so the circle |p| <= r is entered
// sqrt(2 r / a) before the end.
TEST(DoubleIntegrator, TimeToCircleFromRest) {
  EXPECT_NEAR(double_integrator_time_to_circle(4.0, 0.0, 1.0, 0.5), 4.0 - 1.0, 1e-12);
  EXPECT_EQ(double_integrator_time_to_circle(0.1, 0.0, 1.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(double_integrator_time_to_circle(4.0, 0.0, 1.0, 0.0), 4.0);
  // Entered during the first (accelerating) arc: from p = 4, v = -4 (s = 4 - 8 < 0 -> w = +1
  // first), p(t) = 4 - 4t + t^2/2 reaches 1 at t = 4 - sqrt(10).
  EXPECT_NEAR(double_integrator_time_to_circle(4.0, -4.0, 1.0, 1.0), 4.0 - std::sqrt(10.0), 1e-12);
}

TEST(DoubleIntegrator, PairTimeToCircleReducesToOneAxis) {
  const double one = double_integrator_time_to_circle(4.0, 0.0, 1.0, 0.5);
  EXPECT_NEAR(double_integrator_pair_time_to_circle(4.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.5), one, 1e-10);
  // Symmetric axes: both at p from rest, circle radius r enters when p(t) = r / sqrt 2.
  const double r = 0.5;
  const double expect = 4.0 - std::sqrt(2.0 * (r / std::sqrt(2.0)) / 1.0);
  EXPECT_NEAR(double_integrator_pair_time_to_circle(4.0, 0.0, 1.0, 4.0, 0.0, 1.0, r), expect,
              1e-10);
}

TEST(DoubleIntegrator, RejectsNonPositiveBound) {
  EXPECT_THROW(double_integrator_min_time(1.0, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(double_integrator_time_to_circle(1.0, 0.0, 1.0, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace cosim
