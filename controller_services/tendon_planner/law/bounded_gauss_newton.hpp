#pragma once
// A fast solver for the same fixed-t_f penalty problem as bounded_conjugate_gradient.hpp (the
// memo's eq. 4.11, J = 1/2 e^T Q e, e = x(t_f) - x_f, 0 <= u <= u_max of eq. 3.16): a
// box-constrained Levenberg-Marquardt (Gauss-Newton) iteration on the 4 terminal residuals.
// Not the memo's method (section 4.2 uses conjugate gradients); it is ours, for online planning
// (issue 5: <= 50 ms per target). The memo's procedure stays available as
// PlannerMethod::kMemoConjugateGradient.
//
// Why it is fast: J depends on the 4 N controls only through the 4 numbers e, so Gauss-Newton
// needs the 4 x 4N sensitivity S = de/du, and each step solves
//
//   min_d  1/2 (e + S d)^T Q (e + S d) + 1/2 mu |d|^2   s.t.  0 <= u + d <= u_max
//
// through its 4-dimensional concave dual (d_i = clamp(-(S^T lambda)_i / mu, bounds), Newton on
// lambda), i.e. a handful of 4 x 4 solves. Feasible t_f: e -> 0 at a Newton rate; infeasible
// t_f (t_f < T_min): J stops decreasing within a few iterations (the memo's CG needs hundreds
// to show it, section 4.3), which is what makes the T_min search cheap.
//
// S is approximated cell by cell (the exact value of J is always the RK4 integration of
// planner_trajectory.hpp, so only the search direction is approximate): on cell k, A_k =
// df/dx and B_k = df/du of eq. (3.1) are evaluated once at the mid-cell state (x_k +
// x_{k+1}) / 2 by forward differences (B exact: eq. 3.1 is affine in u), the cell's transition
// is Phi_k = exp(A_k dt) and Gamma_k = int_0^dt exp(A_k s) ds B_k (4th-order series), and
// S_k = Phi_{N-1} ... Phi_{k+1} Gamma_k (the backward sweep of the costate eq. 3.7, with a 4 x 4
// matrix costate in place of p).
//
// Units: SI (A for u; J in Q-weighted rad^2).

#include "bounded_conjugate_gradient.hpp"
#include "planner_trajectory.hpp"
#include "planner_types.hpp"

namespace cosim {

struct GaussNewtonOptions {
  int max_iterations = 60;
  double mu_initial = 1e-3;  // LM damping, relative to max_k |S_k|^2 (scale-free)
  // Stop as infeasible when J fell by less than this fraction over the last `stall_window`
  // accepted iterations, or when mu exceeds mu_max (relative) without progress.
  double stall_fraction = 1e-5;
  int stall_window = 3;
  double mu_max = 1e8;
  double jacobian_step = 1e-6;  // rad, rad/s: forward-difference step of A_k
};

// Terminal tolerances (angle_tolerance, rate_tolerance) and u_max are taken from `tol` (the
// same ConjugateGradientOptions the memo's method uses), so both methods answer "reached" by
// the same test. The result's `iterations` counts sensitivity evaluations.
ConjugateGradientResult bounded_gauss_newton(const PlannerDynamics& dyn, const PlanVec& x0,
                                             const PlanVec& xf, const PlanVec& q_diag,
                                             ControlSequence u_initial, const PlannerGrid& grid,
                                             const ConjugateGradientOptions& tol,
                                             const GaussNewtonOptions& opt = {});

// The per-cell approximate sensitivity described above: S[k] is de/du_k (4 x 4, row i = e_i,
// column j = u_j), for x = integrate_states(dyn, x0, u, grid) (passed in, N + 1 states).
std::vector<PlanMat> terminal_sensitivity(const PlannerDynamics& dyn, const ControlSequence& u,
                                          const std::vector<PlanVec>& x, const PlannerGrid& grid,
                                          double jacobian_step = 1e-6);

}  // namespace cosim
