// Unit tests of the eq. (25) cost over a sampled, held-command trajectory.
#include "cmg_energy_time_cost.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace cosim {
namespace {

CmgTrajectorySample sample(double t, double x10, double u1, double u2, double u3) {
  CmgTrajectorySample s;
  s.t = t;
  s.x.theta3_dot = x10;
  s.u = {u1, u2, u3};
  return s;
}

TEST(CmgEq25Cost, ConstantCommandsAndTimeWeight) {
  // 2 |H u1 u2| = 2 * 1000 * 0.01 * 0.02 = 0.4 ft-lb/s; x10 = 0 throughout; k = 1.
  const std::vector<CmgTrajectorySample> s = {sample(0.0, 0.0, 0.01, -0.02, 0.0),
                                              sample(0.5, 0.0, 0.01, -0.02, 0.0),
                                              sample(2.0, 0.0, 0.0, 0.0, 0.0)};
  EXPECT_NEAR(cmg_eq25_cost(s, 0.0), 0.4 * 2.0, 1e-12);
  EXPECT_NEAR(cmg_eq25_cost(s, 1.0), 0.4 * 2.0 + 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(cmg_eq25_integrand(s[0].x, s[0].u, 1.0), 1.4);
}

TEST(CmgEq25Cost, OuterGimbalTermIsExactForLinearX10) {
  // u3 = 0.2 held for 1 s from x10 = -0.1: x10 goes -0.1 -> +0.1, |x10| integrates to 0.05.
  const double u3 = 0.2;
  const std::vector<CmgTrajectorySample> s = {sample(0.0, -0.1, 0.0, 0.0, u3),
                                              sample(1.0, 0.1, 0.0, 0.0, 0.0)};
  EXPECT_NEAR(cmg_eq25_cost(s, 0.0), 13.0 * u3 * 0.05, 1e-12);
  // Same sign: trapezoid. x10 0.1 -> 0.3: integral 0.2.
  const std::vector<CmgTrajectorySample> s2 = {sample(0.0, 0.1, 0.0, 0.0, u3),
                                               sample(1.0, 0.3, 0.0, 0.0, 0.0)};
  EXPECT_NEAR(cmg_eq25_cost(s2, 0.0, {.h = 1000.0, .i_gimbals = 2.0}), 2.0 * u3 * 0.2, 1e-12);
}

TEST(CmgEq25Cost, EdgeCases) {
  EXPECT_EQ(cmg_eq25_cost({}, 1.0), 0.0);
  const std::vector<CmgTrajectorySample> one = {sample(0.0, 0.0, 1.0, 1.0, 1.0)};
  EXPECT_EQ(cmg_eq25_cost(one, 1.0), 0.0);
  const std::vector<CmgTrajectorySample> back = {sample(1.0, 0.0, 0.0, 0.0, 0.0),
                                                 sample(1.0, 0.0, 0.0, 0.0, 0.0)};
  EXPECT_THROW(cmg_eq25_cost(back, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace cosim
