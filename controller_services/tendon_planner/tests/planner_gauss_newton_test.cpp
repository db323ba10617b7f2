// The fast method's pieces (bounded_gauss_newton.hpp) on the reduced model: the per-cell
// approximate sensitivity against the exact discrete adjoint gradient (planner_trajectory.hpp),
// and the Gauss-Newton deciding a feasible and an infeasible final time. SI units.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bounded_gauss_newton.hpp"
#include "time_optimal_planner.hpp"

namespace cosim {
namespace {

const PlanVec kXf{0.3614, 0.3876, 0.0, 0.0};  // figure 4-1
const PlanVec kQ{1.0, 2.0, 1.0, 1.0};

ControlSequence test_control(int n) {
  ControlSequence u(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double s = static_cast<double>(k) / n;
    u[static_cast<std::size_t>(k)] = {1.0 + s, 3.0 - 2.0 * s, 2.0 + std::sin(6.0 * s), 0.5 + s};
  }
  return u;
}

// S^T Q e (the Gauss-Newton's gradient of J) against the exact adjoint gradient: the cell
// linearization of A and B at the mid-cell state is accurate to 0.1 % of the largest component.
TEST(PlannerGaussNewton, SensitivityGradientMatchesTheAdjointGradient) {
  const PlannerDynamics dyn;
  const PlannerGrid grid{0.005, 2};
  const ControlSequence u = test_control(40);
  const PenaltyGradient pg = penalty_gradient(dyn, PlanVec{}, kXf, kQ, u, grid);
  const std::vector<PlanMat> s = terminal_sensitivity(dyn, u, pg.x, grid);
  ASSERT_EQ(s.size(), u.size());
  double gmax = 0.0, err = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    for (std::size_t j = 0; j < 4; ++j) {
      double ga = 0.0;
      for (std::size_t i = 0; i < 4; ++i) ga += s[k][i][j] * kQ[i] * pg.e[i];
      gmax = std::max(gmax, std::abs(pg.g[k][j]));
      err = std::max(err, std::abs(ga - pg.g[k][j]));
    }
  }
  std::printf("  max |g| = %.3e, max |S^T Q e - g| = %.3e\n", gmax, err);
  ASSERT_GT(gmax, 0.0);
  EXPECT_LT(err, 1e-3 * gmax);
}

// A clearly feasible N is reached; N = 40 (5 cells below the figure 4-1 T_min of 45) is not,
// and the solver stops on its own (stall) well before its iteration limit.
TEST(PlannerGaussNewton, DecidesFeasibleAndInfeasibleFinalTimes) {
  const PlannerDynamics dyn;
  const PlannerGrid grid{0.005, 2};
  ConjugateGradientOptions tol;
  GaussNewtonOptions gn;
  const ConjugateGradientResult ok =
      bounded_gauss_newton(dyn, PlanVec{}, kXf, kQ, ControlSequence(60, PlanVec{}), grid, tol, gn);
  EXPECT_TRUE(ok.reached);
  EXPECT_TRUE(within_terminal_tolerance(ok.e, tol));
  const ConjugateGradientResult no =
      bounded_gauss_newton(dyn, PlanVec{}, kXf, kQ, ControlSequence(40, PlanVec{}), grid, tol, gn);
  EXPECT_FALSE(no.reached);
  EXPECT_LT(no.iterations, gn.max_iterations);
  EXPECT_GT(no.J, 1e-5);
  // J never increases along the iterations, and the controls stay in the box of eq. (3.16).
  for (const auto* r : {&ok, &no}) {
    for (std::size_t i = 1; i < r->J_history.size(); ++i) {
      EXPECT_LE(r->J_history[i], r->J_history[i - 1]);
    }
    for (const PlanVec& v : r->u) {
      for (double x : v) {
        EXPECT_GE(x, 0.0);
        EXPECT_LE(x, tol.u_max);
      }
    }
  }
}

}  // namespace
}  // namespace cosim
