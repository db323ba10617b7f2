#pragma once
// The conjugate-gradient method of section 4.2 for the fixed-final-time, free-end-point problem
// (eqs. 4.1-4.9) with the control bounds 0 <= u_i <= u_max of eq. (3.16) handled as Pagurek and
// Woodside do (eq. 4.10 and the three modifications after it):
//
//   1. w_j(t) = 0 on the saturation region W_j, 1 elsewhere (eq. 4.10). Decision: a cell is in
//      W_j when u_j sits on a bound AND the descent direction -g_j points out of the box (at
//      u = 0 with g > 0, at u = u_max with g < 0). A control on a bound that the gradient pulls
//      back inside is free. (The memo only says "saturation region"; counting every bound cell
//      as saturated would freeze controls that the gradient wants to release.)
//   2. Fletcher-Reeves beta of eq. (4.8) with w g in place of g; the direction of eq. (4.7) is
//      s = w g + beta s_prev (so the direction never pushes a saturated control outward).
//   3. u + = u - alpha s (eq. 4.9) truncated at the bounds before J is evaluated.
//
// The first `steepest_descent_iterations` iterations use beta = 0 (section 4.3: "several
// iterations of steepest descent before switching over"); a direction that is not a descent
// direction (g . s <= 0), or a line search that finds no decrease, restarts with beta = 0.
//
// Units: SI (A for u; J in Q-weighted rad^2).

#include <vector>

#include "planner_trajectory.hpp"
#include "planner_types.hpp"

namespace cosim {

struct ConjugateGradientOptions {
  double u_max = 4.4;  // A, eq. (3.16) (the memo's motors are rated 4.4 A)
  int steepest_descent_iterations = 5;
  int max_iterations = 400;
  int restart_every = 0;  // > 0: force beta = 0 every this many CG iterations (0 = never)
  // Stop when the terminal error is within these (the "J is zero within a tolerance" of
  // section 4.3, stated per component rather than on J so it has units).
  double angle_tolerance = 1e-3;  // rad, |theta(t_f) - theta_f| and |phi(t_f) - phi_f|
  double rate_tolerance = 1e-2;   // rad/s, |theta_dot(t_f)| and |phi_dot(t_f)|
  // Stop when J decreased by less than this fraction over the last `stall_window` iterations
  // (the round cannot reach x_f: t_f < T_min).
  double stall_fraction = 1e-3;
  int stall_window = 15;
};

struct ConjugateGradientResult {
  ControlSequence u;
  PlanVec e{};  // x(t_f) - x_f
  double J = 0.0;
  int iterations = 0;             // gradient evaluations after the initial one
  std::vector<double> J_history;  // J before iteration 1, then after each iteration
  bool reached = false;           // terminal error within the tolerances
};

bool within_terminal_tolerance(const PlanVec& e, const ConjugateGradientOptions& o);

ConjugateGradientResult bounded_conjugate_gradient(const PlannerDynamics& dyn, const PlanVec& x0,
                                                   const PlanVec& xf, const PlanVec& q_diag,
                                                   ControlSequence u_initial,
                                                   const PlannerGrid& grid,
                                                   const ConjugateGradientOptions& opt);

}  // namespace cosim
