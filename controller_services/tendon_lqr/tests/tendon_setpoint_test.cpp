// Set-point mapping (alpha, beta, psi) <-> (theta, phi, psi), derived from eq. (2.1).
#include "tendon_setpoint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cosim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Figure 4-1 target: (alpha, beta) = (30, 45) deg is theta_f = 0.3614, phi_f = 0.3876.
TEST(TendonLqrSetpoint, Figure41Target) {
  const TendonJointSetpoint j = to_joint({30 * kDeg, 45 * kDeg, 0.0});
  EXPECT_NEAR(j.theta, 0.3614, 5e-5);
  EXPECT_NEAR(j.phi, 0.3876, 5e-5);
  EXPECT_EQ(j.psi, 0.0);
}

TEST(TendonLqrSetpoint, AxesAndQuadrants) {
  TendonJointSetpoint j = to_joint({30 * kDeg, 0.0, 0.1});  // beta = 0: a pure phi tilt
  EXPECT_NEAR(j.theta, 0.0, 1e-15);
  EXPECT_NEAR(j.phi, 30 * kDeg, 1e-15);
  EXPECT_EQ(j.psi, 0.1);
  j = to_joint({30 * kDeg, 90 * kDeg, 0.0});  // beta = 90: a pure theta tilt
  EXPECT_NEAR(j.theta, 30 * kDeg, 1e-15);
  EXPECT_NEAR(j.phi, 0.0, 1e-15);
  // Chapter 6 quadrants: II is theta > 0, phi < 0; III both < 0; IV theta < 0, phi > 0.
  j = to_joint({30 * kDeg, 135 * kDeg, 0.0});
  EXPECT_GT(j.theta, 0.0);
  EXPECT_LT(j.phi, 0.0);
  j = to_joint({30 * kDeg, 225 * kDeg, 0.0});
  EXPECT_LT(j.theta, 0.0);
  EXPECT_LT(j.phi, 0.0);
  j = to_joint({30 * kDeg, 315 * kDeg, 0.0});
  EXPECT_LT(j.theta, 0.0);
  EXPECT_GT(j.phi, 0.0);
}

// alpha is the angle between the arm's axis (third row of W, eq. 2.3) and the vertical.
TEST(TendonLqrSetpoint, AlphaIsTiltOfArmAxis) {
  for (double a : {5.0, 20.0, 45.0})
    for (double b : {10.0, 80.0, 200.0, 300.0}) {
      const TendonJointSetpoint j = to_joint({a * kDeg, b * kDeg, 0.0});
      EXPECT_NEAR(std::acos(std::cos(j.theta) * std::cos(j.phi)), a * kDeg, 1e-12);
      const TendonPolarSetpoint p = to_polar(j);
      EXPECT_NEAR(p.alpha, a * kDeg, 1e-12);
      EXPECT_NEAR(p.beta, b * kDeg, 1e-12);
    }
  EXPECT_EQ(to_polar({0, 0, 0}).beta, 0.0);
}

}  // namespace
}  // namespace cosim
