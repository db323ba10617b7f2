#pragma once
// Forward state and backward costate integration on the piecewise-constant control grid
// (section 4.2, step 1), and the terminal penalty of eq. (4.11).
//
// The state is integrated by classical RK4 with `substeps` steps per control cell. The costate
// is the exact discrete adjoint of that RK4 map: it is an RK scheme for the costate equation
// p_dot = -(df/dx)^T p of eq. (3.7) (with the penalty of eq. 4.11, H of eq. 4.3 has L = 0), run
// backward from p(t_f) = dK/dx = Q e(t_f) (eq. 4.4), and the control gradient
// g_k = dJ/du_k = integral over cell k of B^T p dt (eqs. 4.5-4.6) is then the exact gradient of
// the discretised J. Exactness matters: the parabolic line search and the Fletcher-Reeves
// directions assume the gradient of the function they minimise.
//
// Units: SI (rad, rad/s, A, s); J in the units of Q times rad^2.

#include <vector>

#include "planner_dynamics.hpp"
#include "planner_types.hpp"

namespace cosim {

struct PlannerGrid {
  double dt = 0.005;  // s, the memo's control cell (section 4.3, "each time step is 5 msec")
  int substeps = 2;   // RK4 steps per cell
};

// x_k at the cell boundaries t = k dt, k = 0..N (N + 1 states). A singular state makes the
// remaining entries NaN.
std::vector<PlanVec> integrate_states(const PlannerDynamics& dyn, const PlanVec& x0,
                                      const ControlSequence& u, const PlannerGrid& grid);

// J = 1/2 e^T Q e with e = x(t_f) - x_f (eq. 4.11); +inf when e is not finite.
double terminal_penalty(const PlanVec& e, const PlanVec& q_diag);

struct PenaltyGradient {
  double J = 0.0;
  PlanVec e{};             // x(t_f) - x_f
  std::vector<PlanVec> x;  // N + 1 states at the cell boundaries
  std::vector<PlanVec> p;  // N + 1 costates dJ/dx_k (p_N = Q e, eq. 4.4)
  std::vector<PlanVec> g;  // N control gradients dJ/du_k (eq. 4.6 integrated over cell k)
};

PenaltyGradient penalty_gradient(const PlannerDynamics& dyn, const PlanVec& x0, const PlanVec& xf,
                                 const PlanVec& q_diag, const ControlSequence& u,
                                 const PlannerGrid& grid);

}  // namespace cosim
