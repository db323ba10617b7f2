// The backward costate integration (eqs. 3.7, 4.4-4.6) against central differences of the
// penalty J of eq. (4.11), the one-axis bang-bang estimate of section 4.3 and the pair analysis
// of eqs. (3.24)-(3.25). SI units.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "axis_bang_bang.hpp"
#include "planner_trajectory.hpp"
#include "solution_analysis.hpp"

namespace cosim {
namespace {

ControlSequence test_controls(int n) {
  ControlSequence u(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double t = k / static_cast<double>(n);
    u[static_cast<std::size_t>(k)] = {1.0 + t, 3.5 - 2.0 * t, 0.5 + 3.0 * t * t, 2.0};
  }
  return u;
}

// Tolerance: the adjoint is the exact derivative of the discretised J up to the O(h^2) error of
// the central-difference A (~1e-9 relative); the reference central difference of J with a
// 1e-4 A step has an O(1e-8) relative truncation error. 1e-5 relative leaves margin.
TEST(PlannerGradient, CostateGradientMatchesCentralDifferencesOfJ) {
  const PlannerDynamics dyn;
  const PlannerGrid grid{0.005, 2};
  const PlanVec x0{}, xf{0.3, 0.2, 0.0, 0.0}, q{1.0, 2.0, 1.0, 1.0};
  const ControlSequence u = test_controls(12);
  const PenaltyGradient g = penalty_gradient(dyn, x0, xf, q, u, grid);
  ASSERT_GT(g.J, 0.0);
  const double du = 1e-4;
  double gmax = 0.0, diff = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    for (std::size_t j = 0; j < 4; ++j) {
      ControlSequence up = u, um = u;
      up[k][j] += du;
      um[k][j] -= du;
      const double jp = penalty_gradient(dyn, x0, xf, q, up, grid).J;
      const double jm = penalty_gradient(dyn, x0, xf, q, um, grid).J;
      const double fd = (jp - jm) / (2.0 * du);
      gmax = std::max(gmax, std::abs(g.g[k][j]));
      diff = std::max(diff, std::abs(fd - g.g[k][j]));
    }
  }
  std::printf("  max|g|=%.4e  max|g - dJ/du (central)|=%.3e\n", gmax, diff);
  EXPECT_LT(diff, 1e-5 * gmax);
  // p_N = Q e (eq. 4.4).
  for (std::size_t i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(g.p.back()[i], q[i] * g.e[i]);
}

TEST(PlannerGradient, InitialCostateIsDJdx0) {
  const PlannerDynamics dyn;
  const PlannerGrid grid{0.005, 2};
  const PlanVec x0{0.05, -0.02, 0.3, 0.1}, xf{0.3, 0.2, 0.0, 0.0}, q{1.0, 2.0, 1.0, 1.0};
  const ControlSequence u = test_controls(10);
  const PenaltyGradient g = penalty_gradient(dyn, x0, xf, q, u, grid);
  for (std::size_t i = 0; i < 4; ++i) {
    PlanVec xp = x0, xm = x0;
    xp[i] += 1e-5;
    xm[i] -= 1e-5;
    const double fd = (penalty_gradient(dyn, xp, xf, q, u, grid).J -
                       penalty_gradient(dyn, xm, xf, q, u, grid).J) /
                      2e-5;
    EXPECT_NEAR(g.p[0][i], fd, 1e-5 * (std::abs(fd) + 1e-3)) << i;
  }
}

// The switch time found by bisection stops the axis at the target: replaying it reproduces the
// target, and phi stays 0 in a theta-only move (u3 = u4 = 0) by symmetry.
TEST(PlannerAxisBangBang, StopsTheAxisAtTheTarget) {
  const PlannerDynamics dyn;
  const AxisBangBang th = axis_bang_bang(dyn, 0, 0.3614, 4.4, 0.005);
  const AxisBangBang ph = axis_bang_bang(dyn, 1, 0.3876, 4.4, 0.005);
  std::printf("  theta: switch %.4f s, stop %.4f s (%d steps); phi: %.4f s, %.4f s (%d)\n",
              th.t_switch, th.t_final, th.steps, ph.t_switch, ph.t_final, ph.steps);
  EXPECT_EQ(th.accelerating, 1);  // I2 drives theta positive
  EXPECT_EQ(ph.accelerating, 3);  // I4 drives phi positive
  EXPECT_GT(th.t_switch, 0.0);
  EXPECT_LT(th.t_switch, th.t_final);
  EXPECT_EQ(th.steps, static_cast<int>(std::ceil(th.t_final / 0.005)));
  // Replay theta with a fine fixed step: u2 = u_max to the switch, u1 = u_max to the stop.
  PlanVec x{};
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) * th.t_final / n;
    PlanVec u{};
    u[t < th.t_switch ? 1 : 0] = 4.4;
    const double h = th.t_final / n;
    const PlanVec f = dyn.f(x, u);
    PlanVec xm{};
    for (std::size_t i = 0; i < 4; ++i) xm[i] = x[i] + 0.5 * h * f[i];
    const PlanVec fm = dyn.f(xm, u);
    for (std::size_t i = 0; i < 4; ++i) x[i] += h * fm[i];
  }
  EXPECT_NEAR(x[0], 0.3614, 2e-4);  // midpoint rule, one-cell switch misalignment
  EXPECT_NEAR(x[2], 0.0, 2e-2);
  EXPECT_EQ(x[1], 0.0);
  EXPECT_EQ(x[3], 0.0);
  // A negative target swaps the roles of the pair.
  EXPECT_EQ(axis_bang_bang(dyn, 1, -0.2, 4.4, 0.005).accelerating, 2);
}

TEST(PlannerPairAnalysis, CountsOneSwitchAndFindsTheSwitchCell) {
  ControlSequence u(10, PlanVec{});
  for (std::size_t k = 0; k < 10; ++k) {
    u[k][3] = k < 4 ? 4.4 : (k == 4 ? 2.0 : 0.0);
    u[k][2] = k < 4 ? 0.0 : (k == 4 ? 1.0 : 4.4);
    u[k][0] = 1.0 + 0.1 * static_cast<double>(k);  // a non-bang-bang pair
    u[k][1] = 2.0;
  }
  const PairAnalysis a = analyse_pair(u, TendonPair::k34, 3, 4.4);
  EXPECT_EQ(a.switches, 1);
  EXPECT_EQ(a.switch_cell, 4);
  EXPECT_DOUBLE_EQ(a.saturated, 0.9);
  EXPECT_EQ(a.decelerating, 2);
  const PairAnalysis b = analyse_pair(u, TendonPair::k12, 1, 4.4);
  EXPECT_DOUBLE_EQ(b.saturated, 0.0);
}

}  // namespace
}  // namespace cosim
