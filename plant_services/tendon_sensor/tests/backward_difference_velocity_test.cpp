// The backward-difference velocity estimate of AI Memo 617 section 7.2, 1b.
#include "backward_difference_velocity.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(BackwardDifferenceVelocity, AnglesPassAndVelocitiesAreDifferencesOfTheAngles) {
  cosim::BackwardDifferenceVelocity bd;
  const double h = 0.005;
  // True velocities in the input are ignored (set to 99).
  auto m0 = bd.push({0.1, 0.2, 0.3, 99, 99, 99}, h);
  EXPECT_EQ(m0.theta, 0.1);
  EXPECT_EQ(m0.phi_dot, 0.0);  // no previous sample: the initial velocity (rest)
  auto m1 = bd.push({0.11, 0.19, 0.3, 99, 99, 99}, h);
  EXPECT_EQ(m1.theta, 0.11);
  EXPECT_NEAR(m1.theta_dot, 2.0, 1e-12);
  EXPECT_NEAR(m1.phi_dot, -2.0, 1e-12);
  EXPECT_NEAR(m1.psi_dot, 0.0, 1e-12);
}

TEST(BackwardDifferenceVelocity, ExactForConstantVelocityLagsHalfAStepOtherwise) {
  cosim::BackwardDifferenceVelocity bd({0.5, 0, 0, 0, 0, 0});
  const double h = 0.005;
  // theta = sin(t): the backward difference at t_k equals cos(t_k - h/2) to O(h^2).
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double t = k * h;
    const auto m = bd.push({std::sin(t), 0.3 * t, 0, 0, 0, 0}, h);
    if (k == 0) continue;
    EXPECT_NEAR(m.phi_dot, 0.3, 1e-12) << k;  // constant velocity: exact
    worst = std::max(worst, std::abs(m.theta_dot - std::cos(t - h / 2)));
  }
  EXPECT_LT(worst, h * h / 24 + 1e-12);
  EXPECT_THROW(bd.push({}, 0.0), std::invalid_argument);
}

}  // namespace
