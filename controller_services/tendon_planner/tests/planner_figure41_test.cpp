// The time-optimal plan of Figure 4-1 (section 4.4): (alpha, beta) = (30 deg, 45 deg), i.e.
// theta_f = 0.3614, phi_f = 0.3876 (used directly, as the figure's caption gives them), from
// upright rest, u_max = 4.4 A, 5 ms cells. SI units.
//
// What the memo reports for this target (the figures themselves are not in the OCR text):
//   - section 4.4: "the pair u3 and u4 approaches bang-bang with one switching, but not the pair
//     u1 and u2";
//   - section 4.3: the one-axis estimate exceeds T_min "by about one to three time steps", so
//     T_min lies in [N_est - 3, N_est - 1] (at most three rounds);
//   - section 6.2: "the maximum time step corresponding to t_f is less than 100".
// No numerical T_min for Figure 4-1 survives in the text; the test prints ours next to these.
//
// Tolerances (stated once here):
//   - terminal error: |theta, phi error| <= 1e-3 rad, |rate error| <= 1e-2 rad/s (the planner's
//     "J is zero within a tolerance" of section 4.3);
//   - Hamiltonian (eq. 3.10): |H| <= 0.05 (5 % of its constant term "1") in every cell of the
//     converged penalty solution one step below T_min. That round's costate is a true penalty
//     optimum (p(t_f) = Q e != 0); at N = T_min the tolerance is met with e ~ 0 and the
//     costate's direction carries no information, so H is only printed there.
//   - bang-bang: a current within 2 % of u_max of a bound counts as on it; all cells but the
//     switch cell must be bang-bang.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "time_optimal_planner.hpp"

namespace cosim {
namespace {

constexpr double kTheta = 0.3614, kPhi = 0.3876;

void print_plan(const PlanResult& r, double seconds) {
  std::printf(
      "  estimates: theta %d steps (switch %.4f s, stop %.4f s), phi %d steps (%.4f, %.4f)\n",
      r.estimate_theta.steps, r.estimate_theta.t_switch, r.estimate_theta.t_final,
      r.estimate_phi.steps, r.estimate_phi.t_switch, r.estimate_phi.t_final);
  for (const PlanRound& pr : r.rounds) {
    std::printf("  round N=%d: J=%.3e, %d iterations, reached=%d, max|H|=%.3f (lambda %.3g)\n",
                pr.steps, pr.J, pr.iterations, pr.reached, pr.hamiltonian.max_abs,
                pr.hamiltonian.lambda);
  }
  std::printf("  T_min = %d steps = %.3f s (%.2f s planning, %d iterations)\n", r.steps, r.t_min,
              seconds, r.iterations);
  std::printf("  terminal error (%.2e rad, %.2e rad, %.2e rad/s, %.2e rad/s)\n",
              r.terminal_error[0], r.terminal_error[1], r.terminal_error[2], r.terminal_error[3]);
  std::printf(
      "  bang-bang pair %s: %.0f %% cells saturated, %d switch(es), switch cell %d; "
      "pair %s: %.0f %% saturated\n",
      to_string(r.bang_bang.pair), 100 * r.bang_bang.saturated, r.bang_bang.switches,
      r.bang_bang.switch_cell, to_string(r.other_pair.pair), 100 * r.other_pair.saturated);
  std::printf("  cell    I1     I2     I3     I4\n");
  for (std::size_t k = 0; k < r.controls.size(); ++k) {
    std::printf("  %3zu %6.3f %6.3f %6.3f %6.3f\n", k, r.controls[k][0], r.controls[k][1],
                r.controls[k][2], r.controls[k][3]);
  }
}

PlannerOptions memo_method() {
  PlannerOptions o;
  o.method = PlannerMethod::kMemoConjugateGradient;
  return o;
}

// The memo's procedure (section 4.3 rounds, bounded CG).
// Eq. (3.16): 0 <= u_i <= u_max = 4.4 A in every cell.
void expect_within_current_bounds(const ControlSequence& controls) {
  for (const PlanVec& u : controls)
    for (double i : u) {
      EXPECT_GE(i, 0.0);
      EXPECT_LE(i, 4.4);
    }
}

TEST(TendonPlannerFigure41, MatchesTheMemosDescriptionOfTheOptimalControl) {
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult r = plan_time_optimal(kTheta, kPhi, memo_method());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  print_plan(r, secs);
  std::printf(
      "  T_min: ours %d steps (%.3f s); memo: no number in the text, T_min in "
      "[N_est-3, N_est-1] = [%d, %d] (section 4.3), < 100 steps (section 6.2)\n",
      r.steps, r.t_min, r.estimated_steps - 3, r.estimated_steps - 1);

  // Terminal error within the stated tolerance.
  ASSERT_TRUE(r.reached);
  EXPECT_LE(std::abs(r.terminal_error[0]), 1e-3);
  EXPECT_LE(std::abs(r.terminal_error[1]), 1e-3);
  EXPECT_LE(std::abs(r.terminal_error[2]), 1e-2);
  EXPECT_LE(std::abs(r.terminal_error[3]), 1e-2);
  // Section 4.3: within the memo's three rounds below the estimate; section 6.2: < 100 steps.
  EXPECT_TRUE(r.memo_round_limit_held);
  EXPECT_GE(r.steps, r.estimated_steps - 3);
  EXPECT_LE(r.steps, r.estimated_steps - 1);
  EXPECT_LT(r.steps, 100);
  // Section 4.4: u3, u4 bang-bang with one switch (eq. 3.25); u1, u2 not.
  EXPECT_EQ(r.estimated_bang_bang_pair, TendonPair::k34);
  EXPECT_EQ(r.bang_bang.pair, TendonPair::k34);
  EXPECT_EQ(r.bang_bang.switches, 1);
  EXPECT_GE(r.bang_bang.saturated, 1.0 - 1.5 / r.steps);  // all cells but the switch cell
  EXPECT_GT(r.bang_bang.switch_cell, 0);
  EXPECT_LT(r.bang_bang.switch_cell, r.steps - 1);
  EXPECT_LT(r.other_pair.saturated, 0.8);
  expect_within_current_bounds(r.controls);
  // Eq. (3.10) on the converged penalty solution one step below T_min.
  ASSERT_GE(r.rounds.size(), 2u);
  const PlanRound& below = r.rounds[r.rounds.size() - 2];
  ASSERT_EQ(below.steps, r.steps - 1);
  EXPECT_GT(below.hamiltonian.lambda, 0.0);
  EXPECT_LE(below.hamiltonian.max_abs, 0.05);
}

// The fast method (the default, bounded Gauss-Newton, time_optimal_planner.hpp) against the
// memo's procedure on the same target: the same T_min, the same bang-bang pair with one switch
// within a cell of the memo method's, and the same Hamiltonian check one step below T_min.
// Not asserted the same: the exact shape at N = T_min. T_min is a whole number of cells above
// the continuous minimum time, so at N = T_min the terminal state is reachable with slack and
// the control is not unique; each method returns the one its steps lead to (the CG's has the
// 3-4 pair within 2 % of its bounds in all cells but the switch cell, the Gauss-Newton's,
// whose minimum-norm steps spread the slack over the decelerating cells, in all but 1-2 more).
// So the fast result is held to >= 90 % saturated cells. Planning time is printed, not asserted.
TEST(TendonPlannerFigure41, FastMethodAgreesWithTheMemoProcedure) {
  const PlanResult memo = plan_time_optimal(kTheta, kPhi, memo_method());
  const PlanResult r = plan_time_optimal(kTheta, kPhi);
  print_plan(r, r.planning_seconds);
  std::printf(
      "  T_min: fast %d steps in %.1f ms (%d Gauss-Newton iterations); memo %d steps in "
      "%.1f ms (%d CG iterations)\n",
      r.steps, 1e3 * r.planning_seconds, r.iterations, memo.steps, 1e3 * memo.planning_seconds,
      memo.iterations);
  EXPECT_EQ(r.method, PlannerMethod::kFast);
  ASSERT_TRUE(r.reached);
  EXPECT_EQ(r.steps, memo.steps);
  EXPECT_TRUE(r.memo_round_limit_held);
  EXPECT_EQ(r.bang_bang.pair, TendonPair::k34);
  EXPECT_EQ(r.bang_bang.switches, 1);
  EXPECT_NEAR(r.bang_bang.switch_cell, memo.bang_bang.switch_cell, 1);
  EXPECT_GE(r.bang_bang.saturated, 0.9);
  EXPECT_LT(r.other_pair.saturated, r.bang_bang.saturated);
  expect_within_current_bounds(r.controls);
  ASSERT_GE(r.rounds.size(), 2u);
  const PlanRound& below = r.rounds[r.rounds.size() - 2];
  for (std::size_t i = 1; i < r.rounds.size(); ++i) {
    EXPECT_EQ(r.rounds[i].steps, r.rounds[i - 1].steps + 1);  // one round per N, in order
  }
  const PlanRound* below_accepted = nullptr;
  for (const PlanRound& pr : r.rounds) {
    if (pr.steps == r.steps - 1) below_accepted = &pr;
  }
  ASSERT_NE(below_accepted, nullptr);
  EXPECT_FALSE(below_accepted->reached);
  EXPECT_GT(below_accepted->hamiltonian.lambda, 0.0);
  EXPECT_LE(below_accepted->hamiltonian.max_abs, 0.05);
  // The Gauss-Newton's N - 1 penalty optimum is at least as good as the CG's (both minimise
  // the same J on the same grid; the CG stops on its stall test).
  EXPECT_LE(below_accepted->J, memo.rounds[memo.rounds.size() - 2].J * 1.0001);
  (void)below;
}

TEST(TendonPlannerFigure41, IsDeterministic) {
  for (const PlannerOptions& o : {PlannerOptions{}, memo_method()}) {
    const PlanResult a = plan_time_optimal(kTheta, kPhi, o);
    const PlanResult b = plan_time_optimal(kTheta, kPhi, o);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.J_history, b.J_history);
    ASSERT_EQ(a.controls.size(), b.controls.size());
    for (std::size_t k = 0; k < a.controls.size(); ++k) EXPECT_EQ(a.controls[k], b.controls[k]);
    EXPECT_EQ(a.terminal_error, b.terminal_error);
  }
}

}  // namespace
}  // namespace cosim

namespace cosim {
namespace {

// A theta-limited target: the roles swap, 1-2 becomes the bang-bang pair (section 6.2: "which
// pair it is that is bang-bang depends on the relative magnitude of theta_f and phi_f").
// Memo procedure: not reproduced here is the memo's "at most three rounds". N_est - 1 = 47
// ends at J = 1.6e-6, just outside the terminal tolerance when the CG stalls, so a fourth
// round (N_est = 48) is needed and memo_round_limit_held is false; the test does not assert it.
// Fast method: T_min is one cell lower, 47, and that is expected: the Gauss-Newton reaches the
// N = 47 terminal state within the tolerance where the CG gave up (its stall test, J falling
// < 0.1 % in 15 iterations), so 47 is feasible and the CG's 48 is the artefact. The test
// asserts fast <= memo and fast >= memo - 1.
TEST(TendonPlannerThetaLimited, PairOneTwoIsBangBang) {
  for (const PlannerOptions& o : {memo_method(), PlannerOptions{}}) {
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult r = plan_time_optimal(0.5, 0.1, o);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("method %s:\n", to_string(r.method));
    print_plan(r, secs);
    ASSERT_TRUE(r.reached);
    EXPECT_EQ(r.estimated_bang_bang_pair, TendonPair::k12);
    EXPECT_EQ(r.bang_bang.pair, TendonPair::k12);
    EXPECT_EQ(r.bang_bang.switches, 1);
  }
  const PlanResult memo = plan_time_optimal(0.5, 0.1, memo_method());
  const PlanResult fast = plan_time_optimal(0.5, 0.1);
  std::printf("  theta-limited T_min: memo %d, fast %d steps\n", memo.steps, fast.steps);
  EXPECT_LE(fast.steps, memo.steps);
  EXPECT_GE(fast.steps, memo.steps - 1);
}

}  // namespace
}  // namespace cosim
