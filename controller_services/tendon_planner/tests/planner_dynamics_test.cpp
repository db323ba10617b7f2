// The Jacobians of the reduced model used by the costate equation (3.7): A = df/dx by central
// differences (checked against a second step) and B = df/du (exact by affinity, eq. 3.1, with
// the sign structure of eq. 3.18). SI units.

#include "planner_dynamics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cosim {
namespace {

const PlanVec kStates[] = {
    {0.0, 0.0, 0.0, 0.0}, {0.2, 0.3, 1.5, -2.0}, {-0.4, 0.1, -3.0, 4.0}, {0.36, 0.39, 0.0, 0.0}};
const PlanVec kControl{0.5, 3.0, 1.2, 4.4};

// Tolerance: the h = 1e-5 and h = 1e-4 central differences differ by the O(h^2) truncation of
// the larger step (~1e-8 |f'''| here) plus round-off (~eps |f| / h ~ 1e-9): 1e-6 relative to
// the largest entry leaves margin and still catches any wrong column or sign.
TEST(PlannerDynamics, StateJacobianAgreesBetweenTwoSteps) {
  const PlannerDynamics dyn;
  for (const PlanVec& x : kStates) {
    const PlanMat a = dyn.dfdx(x, kControl), b = dyn.dfdx(x, kControl, 1e-4);
    double scale = 0.0, diff = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = 0; j < 4; ++j) {
        scale = std::max(scale, std::abs(a[i][j]));
        diff = std::max(diff, std::abs(a[i][j] - b[i][j]));
      }
    }
    std::printf("  x=(%.2f %.2f %.2f %.2f) max|A|=%.3e max|A(1e-5)-A(1e-4)|=%.3e\n", x[0], x[1],
                x[2], x[3], scale, diff);
    EXPECT_LT(diff, 1e-6 * scale);
    // Kinematic rows of eq. (2.60).
    EXPECT_EQ(a[0][2], 1.0);
    EXPECT_EQ(a[1][3], 1.0);
  }
}

// The model is affine in u (eq. 3.1): f(x, u) = f(x, 0) + B(x) u to round-off.
TEST(PlannerDynamics, ControlJacobianIsExactByAffinity) {
  const PlannerDynamics dyn;
  for (const PlanVec& x : kStates) {
    const PlanMat b = dyn.dfdu(x);
    const PlanVec f0 = dyn.f(x, PlanVec{}), fu = dyn.f(x, kControl);
    for (std::size_t i = 0; i < 4; ++i) {
      double pred = f0[i];
      for (std::size_t j = 0; j < 4; ++j) pred += b[i][j] * kControl[j];
      EXPECT_NEAR(fu[i], pred, 1e-10 * (1.0 + std::abs(fu[i])));
    }
    for (std::size_t j = 0; j < 4; ++j) {  // eq. (3.19)
      EXPECT_EQ(b[0][j], 0.0);
      EXPECT_EQ(b[1][j], 0.0);
    }
  }
}

// Eq. (3.18) at the upright position: e = 0 and N is diagonal there (h12 = h21 = 0), so
// I1 / I2 act on theta only, with opposite signs (-Kr h11 / l1, +Kr h11 / l2), and I3 / I4 on
// phi only; I2 and I4 drive the angles positive, as in Table 2-1.
TEST(PlannerDynamics, ControlJacobianHasTheStructureOfEq318AtRest) {
  const PlannerDynamics dyn;
  const PlanMat b = dyn.dfdu(PlanVec{});
  EXPECT_LT(b[2][0], 0.0);
  EXPECT_GT(b[2][1], 0.0);
  EXPECT_LT(b[3][2], 0.0);
  EXPECT_GT(b[3][3], 0.0);
  EXPECT_NEAR(b[2][0], -b[2][1], 1e-12 * std::abs(b[2][1]));  // l1 = l2 at rest
  EXPECT_NEAR(b[3][2], -b[3][3], 1e-12 * std::abs(b[3][3]));
  EXPECT_NEAR(b[2][2], 0.0, 1e-12);
  EXPECT_NEAR(b[3][0], 0.0, 1e-12);
}

}  // namespace
}  // namespace cosim
