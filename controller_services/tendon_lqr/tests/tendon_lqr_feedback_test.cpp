// Feedback law u = u_f - G dx (eq. 6.3) with the clamp 0 <= u_i <= u_max (eq. 5.13).
#include "tendon_lqr_feedback.hpp"

#include <gtest/gtest.h>

namespace cosim {
namespace {

TendonLqrFeedback make(double u_max = 4.4) {
  Eigen::Matrix<double, 4, 6> G = Eigen::Matrix<double, 4, 6>::Zero();
  G(0, 0) = -4.0;  // u1 rises with theta
  G(1, 0) = 4.0;   // u2 falls with theta
  G(2, 1) = -4.0;
  G(3, 1) = 4.0;
  TendonState x_f;
  x_f.theta = 0.3;
  x_f.phi = 0.2;
  return TendonLqrFeedback(x_f, {2.0, 1.0, 2.5, 1.5}, G, u_max);
}

TEST(TendonLqrFeedback, AtSetpointGivesSteadyState) {
  const TendonLqrFeedback fb = make();
  const TendonFeedbackOutput out = fb(fb.setpoint());
  EXPECT_DOUBLE_EQ(out.u.I1, 2.0);
  EXPECT_DOUBLE_EQ(out.u.I4, 1.5);
  EXPECT_FALSE(out.any_saturated());
}

TEST(TendonLqrFeedback, LinearInsideTheLimits) {
  const TendonLqrFeedback fb = make();
  TendonState x = fb.setpoint();
  x.theta += 0.1;  // dx1 = 0.1: u1 = 2 + 0.4, u2 = 1 - 0.4
  const TendonFeedbackOutput out = fb(x);
  EXPECT_NEAR(out.u.I1, 2.4, 1e-12);
  EXPECT_NEAR(out.u.I2, 0.6, 1e-12);
  EXPECT_FALSE(out.any_saturated());
}

TEST(TendonLqrFeedback, ClampsAndReports) {
  const TendonLqrFeedback fb = make();
  TendonState x = fb.setpoint();
  x.theta += 0.7;  // u1 = 4.8 > 4.4, u2 = -1.8 < 0
  const TendonFeedbackOutput out = fb(x);
  EXPECT_DOUBLE_EQ(out.u.I1, 4.4);
  EXPECT_DOUBLE_EQ(out.u.I2, 0.0);
  EXPECT_NEAR(out.u_unclamped.I1, 4.8, 1e-12);
  EXPECT_NEAR(out.u_unclamped.I2, -1.8, 1e-12);
  EXPECT_EQ(out.saturated[0], TendonSaturation::kHigh);
  EXPECT_EQ(out.saturated[1], TendonSaturation::kLow);
  EXPECT_EQ(out.saturated[2], TendonSaturation::kNone);
  EXPECT_TRUE(out.any_saturated());
  EXPECT_THROW(make(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace cosim
