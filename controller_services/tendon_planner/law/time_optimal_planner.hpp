#pragma once
// The free-final-time, time-optimal problem of chapter 3 solved as in section 4.3: a sequence
// of fixed-t_f problems with the terminal penalty J = 1/2 e^T Q e (eq. 4.11), each solved by the
// bounded conjugate gradient (eqs. 4.1-4.10), with t_f = N dt searched upward from three steps
// below the one-axis bang-bang estimate; T_min = the smallest N whose terminal error is within
// the tolerance ("J is zero within a certain tolerance").
//
// x0 = 0 (upright, section 4.3), x_f = (theta_f, phi_f, 0, 0). Q is diagonal, q on every
// component and 2 q on the angle of the bang-bang axis (section 4.3, "Choice of Q"); the
// bang-bang axis is the one whose one-axis estimate is the larger (it limits t_f).
//
// Two methods (PlannerOptions::method):
//   - kMemoConjugateGradient: the memo's procedure above, unchanged (rounds N_est - 3, - 2, ...
//     upward, each solved by the bounded CG from u ~ 0 or the previous round, eq. 4.12).
//   - kFast (default; ours, for online planning, issue 5's <= 50 ms): the same penalty problem
//     and the same "reached" test, solved by the box-constrained Gauss-Newton of
//     bounded_gauss_newton.hpp, which settles an infeasible N in a few iterations instead of
//     hundreds. The N search starts at N_est - 1 (the memo's "one to three steps" above T_min)
//     from the one-axis bang-bang controls stretched to N, walks down while N is reached (warm
//     starts: the previous control compressed to N - 1) and up while it is not; the accepted N
//     is then re-solved from the converged N - 1 penalty solution stretched to N, as the memo's
//     last round is (so the limiting pair comes out bang-bang the same way). T_min is the
//     smallest N reached with N - 1 not reached. The one-axis estimates use a coarser RK4 step
//     (fast_estimate_step) and a 1e-6 s bisection. A stronger optimizer can reach an N the CG
//     gave up on: T_min may then be one cell below the memo procedure's (see the tests).
//
// Units: SI (rad, rad/s, A, s).

#include <vector>

#include "axis_bang_bang.hpp"
#include "bounded_conjugate_gradient.hpp"
#include "bounded_gauss_newton.hpp"
#include "planner_types.hpp"
#include "solution_analysis.hpp"
#include "tendon_types.hpp"

namespace cosim {

enum class PlannerMethod { kFast, kMemoConjugateGradient };

inline const char* to_string(PlannerMethod m) noexcept {
  return m == PlannerMethod::kFast ? "fast" : "memo";
}

struct PlannerOptions {
  PlannerMethod method = PlannerMethod::kFast;
  TendonParameters parameters{};
  double u_max = 4.4;             // A, eq. (3.16)
  double dt = 0.005;              // s, the control cell (section 4.3)
  int substeps = 2;               // RK4 steps per cell (2.5 ms)
  double jacobian_step = 1e-5;    // rad, rad/s (see planner_dynamics.hpp)
  double q = 1.0;                 // Q entries (rad^-2, (rad/s)^-2 taken alike)
  double bang_bang_weight = 2.0;  // factor on the bang-bang angle's q (section 4.3)
  // Rounds: the memo starts three steps below the estimate and needs at most three rounds
  // (N_est - 3, - 2, - 1). When none of those reaches x_f within the tolerance, up to
  // `extra_rounds` more (N_est, N_est + 1, ...) are run and `memo_round_limit_held` is false.
  int steps_below_estimate = 3;
  int max_rounds = 3;
  int extra_rounds = 2;
  // Decision: each round after the first starts from the previous round's control stretched to
  // the new N (the memo restarts from u ~ 0, eq. 4.12, every round; this only saves iterations).
  bool warm_start = true;
  double initial_current = 0.0;   // A, eq. (4.12): u ~ 0
  ConjugateGradientOptions cg{};  // cg.u_max is overwritten by u_max; the terminal
                                  // tolerances apply to both methods
  // kFast only.
  GaussNewtonOptions gauss_newton{};
  int fast_start_below_estimate = 1;    // first N = N_est - this
  bool fast_resolve_from_below = true;  // re-solve the accepted N from the N - 1 solution
  double memo_estimate_step = 1e-4;     // s, RK4 step of the one-axis estimates (memo method)
  double fast_estimate_step = 2.5e-3;   // s, the same for kFast (the planner's RK4 substep)
};

struct PlanRound {
  int steps = 0;
  double J = 0.0;
  PlanVec terminal_error{};
  int iterations = 0;
  bool reached = false;
  ControlSequence controls;        // the round's final control
  std::vector<double> J_history;   // J per iteration
  HamiltonianProfile hamiltonian;  // eq. (3.10) check on the round's final control (kFast:
                                   // only for N = steps and steps - 1; empty otherwise)
};

struct PlanResult {
  double theta_f = 0.0, phi_f = 0.0;   // rad
  double u_max = 0.0;                  // A
  double dt = 0.0;                     // s
  int steps = 0;                       // N: T_min = N dt
  double t_min = 0.0;                  // s
  bool reached = false;                // terminal error within the tolerance at N
  bool memo_round_limit_held = false;  // found within the memo's three rounds (kFast: N_est - 3
                                       // <= steps <= N_est - 1, the same range)
  ControlSequence controls;            // N x 4 currents (A)
  std::vector<PlanVec> states;         // N + 1 states at the cell boundaries
  PlanVec terminal_error{};            // x(t_f) - x_f (rad, rad, rad/s, rad/s)
  double J = 0.0;                      // eq. (4.11) at the solution
  PlanVec q_diag{};                    // the Q used
  AxisBangBang estimate_theta, estimate_phi;              // the one-axis estimates of section 4.3
  int estimated_steps = 0;                                // max of the two
  TendonPair estimated_bang_bang_pair = TendonPair::k12;  // the axis whose estimate is larger
  PairAnalysis bang_bang;          // the pair found bang-bang in the solution (and its switch)
  PairAnalysis other_pair;         // the other pair
  HamiltonianProfile hamiltonian;  // eq. (3.10) check on the solution
  int iterations = 0;              // CG iterations, all rounds
  std::vector<double> J_history;   // the accepted round's J per iteration
  std::vector<PlanRound> rounds;   // every round, by increasing N (one per N)
  PlannerMethod method = PlannerMethod::kFast;
  double planning_seconds = 0.0;  // wall time of plan_time_optimal (a measurement, not a result)
};

// Plans the move from upright rest to (theta_f, phi_f) at rest. Throws std::invalid_argument
// for |theta_f| or |phi_f| >= pi/2 or non-positive u_max / dt.
PlanResult plan_time_optimal(double theta_f, double phi_f, const PlannerOptions& options = {});

// The same move from the state x0 = (theta, phi, theta_dot, phi_dot) of the reduced model
// (ours, issue 18: a planner process plans from where the arm is when a target arrives, e.g.
// at rest at the previous target). The one-axis estimates start there too (axis_bang_bang's
// `start`); x0 = 0 is exactly the function above. Throws std::invalid_argument for a start
// outside |theta|, |phi| < pi/2 or not finite.
PlanResult plan_time_optimal(const PlanVec& x0, double theta_f, double phi_f,
                             const PlannerOptions& options = {});

}  // namespace cosim
