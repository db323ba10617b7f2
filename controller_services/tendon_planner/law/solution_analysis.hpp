#pragma once
// Checks of a planned control against the necessary conditions of chapter 3:
//   - the bang-bang form of a pair (eqs. 3.24, 3.25): one tendon at u_max and its antagonist at
//     0 in every cell, with a single switch;
//   - the Hamiltonian H = 1 + p^T (F + B u) of eq. (3.5), which must vanish along a time-optimal
//     solution (eq. 3.10).
//
// The penalty problem of eq. (4.11) has its own costate p (p(t_f) = Q e, eq. 4.4), which is the
// time-optimal costate up to a positive factor lambda (the multiplier of the terminal
// constraint): H = 1 + lambda p^T f. lambda is not known, so it is taken as the one that makes
// the mean of H over the cells zero, lambda = -1 / mean(p^T f); H(t) = 0 along the solution then
// becomes "p^T f is constant", the invariance of H for an autonomous problem, plus
// lambda > 0 (increasing t_f lowers J: dJ/dt_f = p^T f(t_f) < 0).
//
// Units: SI (A for u); H is dimensionless.

#include <vector>

#include "planner_trajectory.hpp"
#include "planner_types.hpp"

namespace cosim {

struct PairAnalysis {
  TendonPair pair = TendonPair::k12;
  int accelerating = 0;    // tendon index (0..3) expected at u_max first
  int decelerating = 0;    // its antagonist
  double saturated = 0.0;  // fraction of cells in bang-bang form (one at u_max, one at 0)
  int switches = 0;        // sign changes of u_acc - u_dec over cells with |diff| > tol u_max
  int switch_cell = -1;    // first cell where u_acc is no longer at u_max (-1: never)
};

// tol: a current within tol * u_max of a bound counts as on it.
PairAnalysis analyse_pair(const ControlSequence& u, TendonPair pair, int accelerating, double u_max,
                          double tol = 0.02);

struct HamiltonianProfile {
  std::vector<double> H;  // one value per cell, normalised as in the header comment
  double lambda = 0.0;    // -1 / mean(p^T f); > 0 expected
  double max_abs = 0.0;   // max |H|
};

// g must come from penalty_gradient() for the same u (it carries x_k and p_k).
HamiltonianProfile normalised_hamiltonian(const PlannerDynamics& dyn, const ControlSequence& u,
                                          const PenaltyGradient& g);

}  // namespace cosim
