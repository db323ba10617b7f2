// cmg_pd's law against the model it controls: eq. (23) of NASA CR-66904 (CmgSimplifiedModel),
// fed the law's command, must give each axis exactly the damped oscillator asked for while the
// command is inside its bound, x2' = -kp x1 - kd x2 and x4' = -kp x3 - kd x4, with x6' = 0
// (eq. 26). Tolerance 1e-12 relative: only rounding separates the two sides.
#include "cmg_pd_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cmg_simplified_model.hpp"

namespace {

TEST(CmgPdLaw, GivesEachAxisTheAskedAccelerationThroughEquation23) {
  const cosim::CmgPdLawParameters p;
  const cosim::CmgPdLaw law(p);
  const cosim::CmgSimplifiedModel model;
  for (int i = 0; i < 100; ++i) {
    cosim::CmgState x{};
    x.theta_x = 1e-4 * std::sin(i);
    x.theta_x_dot = 1e-5 * std::cos(3 * i);
    x.theta_y = -2e-4 * std::cos(i);
    x.theta_y_dot = 2e-5 * std::sin(5 * i);
    x.theta1 = 0.1 * std::sin(7 * i);
    x.theta2 = 0.05 * std::cos(11 * i);
    x.theta3 = 0.3 * i;
    x.theta3_dot = 0.01 * std::sin(13 * i);
    const cosim::CmgCommand u = law(x);
    const cosim::CmgState dx = model.derivatives(x, u, {});
    const double ax = -p.kp * x.theta_x - p.kd * x.theta_x_dot;
    const double ay = -p.kp * x.theta_y - p.kd * x.theta_y_dot;
    EXPECT_NEAR(dx.theta_x_dot, ax, 1e-12 * std::abs(ax) + 1e-18) << "state " << i;
    EXPECT_NEAR(dx.theta_y_dot, ay, 1e-12 * std::abs(ay) + 1e-18) << "state " << i;
    EXPECT_NEAR(dx.theta_z_dot, 0.0, 1e-18) << "state " << i;
  }
}

TEST(CmgPdLaw, NeverAsksMoreThanTheReportsTorqueBound) {
  // A large error saturates: sigma = +-1, so u1^2 + u2^2 = 2 alpha^2 at most (eqs. 37, 40, 41).
  const cosim::CmgPdLawParameters p;
  cosim::CmgState x{};
  x.theta_x = 1.0;
  x.theta_y = -1.0;
  const cosim::CmgCommand u = cosim::CmgPdLaw(p)(x);
  EXPECT_NEAR(std::hypot(u.u1, u.u2), std::sqrt(2.0) * p.alpha, 1e-15);
}

}  // namespace
