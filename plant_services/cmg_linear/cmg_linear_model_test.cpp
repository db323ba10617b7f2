// cmg_linear_plant's model against the plant it linearizes: for a small command held over a
// step from near the origin, eq. (23) (CmgSimplifiedModel integrated by CmgPlantStepper, CVODE)
// and the closed form differ only by eq. (23)'s products (x7 x10, x8 x10, x7 u1, the turn of
// x9), second order in the gimbal angles and rates: within 1e-5 of the step's change in the
// rates here (measured 3e-9 from the origin, where the gimbals start at rest).
#include "cmg_linear_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cmg_model_factory.hpp"
#include "cmg_plant_stepper.hpp"

namespace {

double change_x2(const cosim::CmgState& a, const cosim::CmgState& b) {
  return std::abs(b.theta_x_dot - a.theta_x_dot);
}

TEST(CmgLinearModel, IsEquation23AtZeroGimbalAngles) {
  const cosim::CmgLinearModel linear;
  cosim::CmgPlantStepper stepper(cosim::make_cmg_model("simplified"));
  const cosim::CmgCommand u{1e-3, -2e-3, 5e-4};
  const double h = 0.005;
  for (const double angle : {0.0, 1e-4}) {
    cosim::CmgState x{};
    x.theta_x = 7.5e-4;
    x.theta1 = x.theta2 = angle;
    const cosim::CmgState a = linear.step(x, u, h);
    const cosim::CmgState b = stepper.step(x, u, {}, 0.0, h);
    const double scale = change_x2(x, b);
    const double tol = 1e-5 * scale;
    EXPECT_NEAR(a.theta_x_dot, b.theta_x_dot, tol) << "gimbal angles " << angle;
    EXPECT_NEAR(a.theta_y_dot, b.theta_y_dot, tol) << "gimbal angles " << angle;
    EXPECT_NEAR(a.theta_x, b.theta_x, tol * h + 1e-18) << "gimbal angles " << angle;
    EXPECT_NEAR(a.theta1, b.theta1, 1e-15);
    EXPECT_NEAR(a.theta3_dot, b.theta3_dot, 1e-15);
  }
}

}  // namespace
