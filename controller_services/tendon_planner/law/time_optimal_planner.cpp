#include "time_optimal_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace cosim {
namespace {

// Resample a control onto n cells by its value at the stretched cell centres (piecewise
// constant: the cell containing the centre).
ControlSequence stretch(const ControlSequence& u, int n) {
  ControlSequence out(static_cast<std::size_t>(n));
  const double ratio = static_cast<double>(u.size()) / n;
  for (int k = 0; k < n; ++k) {
    auto src = static_cast<std::size_t>((k + 0.5) * ratio);
    out[static_cast<std::size_t>(k)] = u[std::min(src, u.size() - 1)];
  }
  return out;
}

}  // namespace

PlanResult plan_time_optimal(double theta_f, double phi_f, const PlannerOptions& options) {
  const double half_pi = 0.5 * std::numbers::pi;
  if (!(std::abs(theta_f) < half_pi) || !(std::abs(phi_f) < half_pi)) {
    throw std::invalid_argument("plan_time_optimal: |theta_f|, |phi_f| must be < pi/2");
  }
  if (!(options.u_max > 0.0) || !(options.dt > 0.0) || options.substeps < 1) {
    throw std::invalid_argument("plan_time_optimal: u_max, dt, substeps must be positive");
  }
  const PlannerDynamics dyn(options.parameters, options.jacobian_step);
  const PlannerGrid grid{options.dt, options.substeps};
  ConjugateGradientOptions cg = options.cg;
  cg.u_max = options.u_max;

  PlanResult r;
  r.theta_f = theta_f, r.phi_f = phi_f, r.u_max = options.u_max, r.dt = options.dt;
  // Section 4.3, "Choice of t_f": the one-axis bang-bang estimates.
  r.estimate_theta = axis_bang_bang(dyn, 0, theta_f, options.u_max, options.dt);
  r.estimate_phi = axis_bang_bang(dyn, 1, phi_f, options.u_max, options.dt);
  const bool phi_limits = r.estimate_phi.steps >= r.estimate_theta.steps;
  r.estimated_steps = std::max(r.estimate_theta.steps, r.estimate_phi.steps);
  r.estimated_bang_bang_pair = phi_limits ? TendonPair::k34 : TendonPair::k12;
  // Section 4.3, "Choice of Q".
  r.q_diag.fill(options.q);
  r.q_diag[phi_limits ? 1 : 0] = options.bang_bang_weight * options.q;

  const PlanVec x0{};
  const PlanVec xf{theta_f, phi_f, 0.0, 0.0};
  const int n_first = std::max(1, r.estimated_steps - options.steps_below_estimate);
  const int n_rounds = options.max_rounds + options.extra_rounds;
  ConjugateGradientResult best;
  ControlSequence start(static_cast<std::size_t>(n_first), PlanVec{});
  for (PlanVec& v : start) v.fill(options.initial_current);
  for (int round = 0; round < n_rounds; ++round) {
    const int n = n_first + round;
    if (round > 0) {
      if (options.warm_start) {
        start = stretch(best.u, n);
      } else {
        start.assign(static_cast<std::size_t>(n), PlanVec{});
        for (PlanVec& v : start) v.fill(options.initial_current);
      }
    }
    best = bounded_conjugate_gradient(dyn, x0, xf, r.q_diag, start, grid, cg);
    PlanRound pr{n, best.J, best.e, best.iterations, best.reached, best.u, best.J_history, {}};
    pr.hamiltonian =
        normalised_hamiltonian(dyn, best.u, penalty_gradient(dyn, x0, xf, r.q_diag, best.u, grid));
    r.rounds.push_back(std::move(pr));
    r.iterations += best.iterations;
    if (best.reached) {
      r.memo_round_limit_held = round < options.max_rounds;
      break;
    }
  }
  r.reached = best.reached;
  r.steps = static_cast<int>(best.u.size());
  r.t_min = r.steps * options.dt;
  r.controls = best.u;
  r.terminal_error = best.e;
  r.J = best.J;
  r.J_history = best.J_history;

  const PenaltyGradient pg = penalty_gradient(dyn, x0, xf, r.q_diag, r.controls, grid);
  r.states = pg.x;
  r.hamiltonian = normalised_hamiltonian(dyn, r.controls, pg);
  const PairAnalysis a12 =
      analyse_pair(r.controls, TendonPair::k12, r.estimate_theta.accelerating, options.u_max);
  const PairAnalysis a34 =
      analyse_pair(r.controls, TendonPair::k34, r.estimate_phi.accelerating, options.u_max);
  const bool p34 = a34.saturated >= a12.saturated;
  r.bang_bang = p34 ? a34 : a12;
  r.other_pair = p34 ? a12 : a34;
  return r;
}

}  // namespace cosim
