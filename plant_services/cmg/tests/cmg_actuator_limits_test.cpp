// Unit tests of CmgActuatorLimits (section IV-D: |theta1_dot|, |theta2_dot| <= 5 deg/s,
// |theta3_dot| <= 20 deg/s; section IV-C: |theta3_ddot| <= beta = 0.1745 rad/s^2).
#include "cmg_actuator_limits.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

namespace cosim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(CmgActuatorLimits, DefaultsAreTheReportsLimits) {
  const CmgActuatorLimitValues v;
  EXPECT_DOUBLE_EQ(v.max_theta1_dot, std::numbers::pi / 36.0);  // alpha = 0.0872 rad/s
  EXPECT_DOUBLE_EQ(v.max_theta2_dot, 5.0 * kDeg);
  EXPECT_DOUBLE_EQ(v.max_theta3_dot, 20.0 * kDeg);
  EXPECT_EQ(v.max_theta3_ddot, 0.1745);
}

TEST(CmgActuatorLimits, WithinLimitsPassesUnchangedAndReportsNothing) {
  const CmgActuatorLimits lim;
  CmgState x;
  x.theta3_dot = 0.1;
  const CmgCommand u{0.087, -0.087, -0.17};
  const CmgLimitedCommand r = lim.apply(x, u, 1e-3);
  EXPECT_EQ(r.applied, u);
  EXPECT_FALSE(r.saturation.any());
  EXPECT_EQ(lim.apply(x, CmgCommand{5.0 * kDeg, -5.0 * kDeg, 0.1745}, 1e-3).saturation,
            CmgSaturation{});  // exactly at the limits is not saturated
}

TEST(CmgActuatorLimits, ClipsEachRateAndReportsExactlyWhich) {
  const CmgActuatorLimits lim;
  const CmgState x;
  {
    const CmgLimitedCommand r = lim.apply(x, CmgCommand{0.2, 0.01, 0.0}, 1e-3);
    EXPECT_EQ(r.applied, (CmgCommand{5.0 * kDeg, 0.01, 0.0}));
    EXPECT_EQ(r.saturation, (CmgSaturation{true, false, false, false}));
  }
  {
    const CmgLimitedCommand r = lim.apply(x, CmgCommand{0.0, -0.2, 0.5}, 1e-3);
    EXPECT_EQ(r.applied, (CmgCommand{0.0, -5.0 * kDeg, 0.1745}));
    EXPECT_EQ(r.saturation, (CmgSaturation{false, true, true, false}));
  }
  {
    const CmgLimitedCommand r = lim.apply(x, CmgCommand{-1.0, 1.0, -1.0}, 0.0);
    EXPECT_EQ(r.applied, (CmgCommand{-5.0 * kDeg, 5.0 * kDeg, -0.1745}));
    EXPECT_EQ(r.saturation, (CmgSaturation{true, true, true, false}));
  }
}

// The outer gimbal rate: u3 is reduced so that x10 + u3 h stays within +-20 deg/s.
TEST(CmgActuatorLimits, KeepsOuterGimbalRateWithinItsBoundOverTheStep) {
  const CmgActuatorLimits lim;
  const double w_max = 20.0 * kDeg;
  const double h = 0.01;
  CmgState x;
  x.theta3_dot = w_max - 0.001;  // room for 0.1 rad/s^2 over 10 ms
  {
    const CmgLimitedCommand r = lim.apply(x, CmgCommand{0.0, 0.0, 0.15}, h);
    EXPECT_NEAR(r.applied.u3, 0.1, 1e-12);
    EXPECT_LE(x.theta3_dot + r.applied.u3 * h, w_max);
    EXPECT_EQ(r.saturation, (CmgSaturation{false, false, false, true}));
  }
  {  // clipped by beta first (0.3 -> 0.1745), then by the rate bound (-> 0.1)
    const CmgLimitedCommand r = lim.apply(x, CmgCommand{0.0, 0.0, 0.3}, h);
    EXPECT_NEAR(r.applied.u3, 0.1, 1e-12);
    EXPECT_EQ(r.saturation, (CmgSaturation{false, false, true, true}));
  }
  {  // decelerating is not limited by the rate bound
    const CmgLimitedCommand r = lim.apply(x, CmgCommand{0.0, 0.0, -0.15}, h);
    EXPECT_EQ(r.applied.u3, -0.15);
    EXPECT_FALSE(r.saturation.any());
  }
  {  // at -w_max, accelerating further negative is stopped: u3 = 0
    x.theta3_dot = -w_max;
    const CmgLimitedCommand r = lim.apply(x, CmgCommand{0.0, 0.0, -0.1}, h);
    EXPECT_EQ(r.applied.u3, 0.0);
    EXPECT_TRUE(r.saturation.theta3_dot);
  }
  {  // far beyond the bound: full deceleration towards it
    x.theta3_dot = w_max + 0.1;
    const CmgLimitedCommand r = lim.apply(x, CmgCommand{0.0, 0.0, 0.05}, h);
    EXPECT_EQ(r.applied.u3, -0.1745);
    EXPECT_EQ(r.saturation, (CmgSaturation{false, false, false, true}));
  }
}

TEST(CmgActuatorLimits, RejectsNegativeStepAndNonPositiveLimits) {
  EXPECT_THROW(CmgActuatorLimits{}.apply(CmgState{}, CmgCommand{}, -1e-3), std::invalid_argument);
  CmgActuatorLimitValues v;
  v.max_theta3_dot = 0.0;
  EXPECT_THROW(CmgActuatorLimits{v}, std::invalid_argument);
}

}  // namespace
}  // namespace cosim
