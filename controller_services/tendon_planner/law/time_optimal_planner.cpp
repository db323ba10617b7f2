#include "time_optimal_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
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

// kFast's first guess: each axis's one-axis bang-bang control (section 4.3), its switch and
// stop times scaled down when the axis's stop time exceeds n cells.
ControlSequence bang_bang_guess(const AxisBangBang& theta, const AxisBangBang& phi, int n,
                                double dt, double u_max) {
  ControlSequence u(static_cast<std::size_t>(n), PlanVec{});
  for (const AxisBangBang* a : {&theta, &phi}) {
    if (!(a->t_final > 0.0)) continue;
    const double scale = std::min(1.0, n * dt / a->t_final);
    const double ts = a->t_switch * scale, tf = a->t_final * scale;
    for (int k = 0; k < n; ++k) {
      const double t = (k + 0.5) * dt;
      auto& cell = u[static_cast<std::size_t>(k)];
      if (t < ts) {
        cell[static_cast<std::size_t>(a->accelerating)] = u_max;
      } else if (t < tf) {
        cell[static_cast<std::size_t>(a->decelerating)] = u_max;
      }
    }
  }
  return u;
}

struct Problem {
  const PlannerDynamics& dyn;
  PlannerGrid grid;
  ConjugateGradientOptions cg;
  PlanVec x0{}, xf{}, q{};
};

PlanRound make_round(const Problem& p, const ConjugateGradientResult& c) {
  PlanRound pr{
      static_cast<int>(c.u.size()), c.J, c.e, c.iterations, c.reached, c.u, c.J_history, {}};
  pr.hamiltonian =
      normalised_hamiltonian(p.dyn, c.u, penalty_gradient(p.dyn, p.x0, p.xf, p.q, c.u, p.grid));
  return pr;
}

// The memo's procedure (section 4.3): N_est - 3 upward.
void search_memo(const Problem& p, const PlannerOptions& options, PlanResult& r,
                 ConjugateGradientResult& best) {
  const int n_first = std::max(1, r.estimated_steps - options.steps_below_estimate);
  const int n_rounds = options.max_rounds + options.extra_rounds;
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
    best = bounded_conjugate_gradient(p.dyn, p.x0, p.xf, p.q, start, p.grid, p.cg);
    r.rounds.push_back(make_round(p, best));
    r.iterations += best.iterations;
    if (best.reached) {
      r.memo_round_limit_held = round < options.max_rounds;
      break;
    }
  }
}

// kFast (header comment).
void search_fast(const Problem& p, const PlannerOptions& options, PlanResult& r,
                 ConjugateGradientResult& best) {
  auto solve = [&](ControlSequence start) {
    ConjugateGradientResult c = bounded_gauss_newton(p.dyn, p.x0, p.xf, p.q, std::move(start),
                                                     p.grid, p.cg, options.gauss_newton);
    r.iterations += c.iterations;
    return c;
  };
  std::vector<ConjugateGradientResult> tried;
  int n = std::max(1, r.estimated_steps - options.fast_start_below_estimate);
  ConjugateGradientResult c =
      solve(bang_bang_guess(r.estimate_theta, r.estimate_phi, n, options.dt, options.u_max));
  std::optional<ConjugateGradientResult> feasible, infeasible;
  bool walked_down = false;
  if (c.reached) {
    walked_down = true;
    feasible = c;
    tried.push_back(std::move(c));
    while (n > 1) {
      ConjugateGradientResult d = solve(stretch(feasible->u, n - 1));
      const bool ok = d.reached;
      tried.push_back(d);
      if (!ok) {
        infeasible = std::move(d);
        break;
      }
      feasible = std::move(d);
      --n;
    }
  } else {
    infeasible = c;
    tried.push_back(std::move(c));
    const int n_last = r.estimated_steps + options.extra_rounds;
    while (n < n_last) {
      ++n;
      ConjugateGradientResult d = solve(stretch(infeasible->u, n));
      tried.push_back(d);
      if (d.reached) {
        feasible = std::move(d);
        break;
      }
      infeasible = std::move(d);
    }
  }
  if (options.fast_resolve_from_below && walked_down && feasible && infeasible) {
    // (Walking up, the accepted N already started from the N - 1 solution.)
    // The memo's last round: N from the converged N - 1 penalty solution.
    ConjugateGradientResult polished = solve(stretch(infeasible->u, n));
    if (polished.reached) {
      for (auto& t : tried) {
        if (static_cast<int>(t.u.size()) == n) t = polished;
      }
      feasible = std::move(polished);
    }
  }
  best = feasible ? *feasible : *infeasible;
  std::sort(tried.begin(), tried.end(),
            [](const auto& a, const auto& b) { return a.u.size() < b.u.size(); });
  // The Hamiltonian check (eq. 3.10) costs a full costate sweep: only the accepted N and N - 1.
  for (const auto& t : tried) {
    const int nt = static_cast<int>(t.u.size());
    const int nb = static_cast<int>(best.u.size());
    if (nt == nb || nt == nb - 1) {
      r.rounds.push_back(make_round(p, t));
    } else {
      r.rounds.push_back(PlanRound{nt, t.J, t.e, t.iterations, t.reached, t.u, t.J_history, {}});
    }
  }
  const int steps = static_cast<int>(best.u.size());
  r.memo_round_limit_held =
      best.reached && steps >= r.estimated_steps - 3 && steps <= r.estimated_steps - 1;
}

}  // namespace

PlanResult plan_time_optimal(double theta_f, double phi_f, const PlannerOptions& options) {
  return plan_time_optimal(PlanVec{}, theta_f, phi_f, options);
}

PlanResult plan_time_optimal(const PlanVec& x0, double theta_f, double phi_f,
                             const PlannerOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const double half_pi = 0.5 * std::numbers::pi;
  if (!(std::abs(theta_f) < half_pi) || !(std::abs(phi_f) < half_pi)) {
    throw std::invalid_argument("plan_time_optimal: |theta_f|, |phi_f| must be < pi/2");
  }
  if (!(std::abs(x0[0]) < half_pi) || !(std::abs(x0[1]) < half_pi) || !std::isfinite(x0[2]) ||
      !std::isfinite(x0[3])) {
    throw std::invalid_argument(
        "plan_time_optimal: the start state must be finite with |theta|, |phi| < pi/2");
  }
  if (!(options.u_max > 0.0) || !(options.dt > 0.0) || options.substeps < 1) {
    throw std::invalid_argument("plan_time_optimal: u_max, dt, substeps must be positive");
  }
  const bool fast = options.method == PlannerMethod::kFast;
  const PlannerDynamics dyn(options.parameters, options.jacobian_step);
  ConjugateGradientOptions cg = options.cg;
  cg.u_max = options.u_max;

  PlanResult r;
  r.method = options.method;
  r.theta_f = theta_f, r.phi_f = phi_f, r.u_max = options.u_max, r.dt = options.dt;
  // Section 4.3, "Choice of t_f": the one-axis bang-bang estimates.
  const double h_est = fast ? options.fast_estimate_step : options.memo_estimate_step;
  const double sw_tol = fast ? 1e-6 : 1e-10;
  r.estimate_theta = axis_bang_bang(dyn, 0, theta_f, options.u_max, options.dt, h_est, sw_tol, x0);
  r.estimate_phi = axis_bang_bang(dyn, 1, phi_f, options.u_max, options.dt, h_est, sw_tol, x0);
  const bool phi_limits = r.estimate_phi.steps >= r.estimate_theta.steps;
  r.estimated_steps = std::max(r.estimate_theta.steps, r.estimate_phi.steps);
  r.estimated_bang_bang_pair = phi_limits ? TendonPair::k34 : TendonPair::k12;
  // Section 4.3, "Choice of Q".
  r.q_diag.fill(options.q);
  r.q_diag[phi_limits ? 1 : 0] = options.bang_bang_weight * options.q;

  const Problem p{dyn, PlannerGrid{options.dt, options.substeps}, cg,
                  x0,  PlanVec{theta_f, phi_f, 0.0, 0.0},         r.q_diag};
  ConjugateGradientResult best;
  if (fast) {
    search_fast(p, options, r, best);
  } else {
    search_memo(p, options, r, best);
  }
  r.reached = best.reached;
  r.steps = static_cast<int>(best.u.size());
  r.t_min = r.steps * options.dt;
  r.controls = best.u;
  r.terminal_error = best.e;
  r.J = best.J;
  r.J_history = best.J_history;

  const PenaltyGradient pg = penalty_gradient(dyn, p.x0, p.xf, r.q_diag, r.controls, p.grid);
  r.states = pg.x;
  r.hamiltonian = normalised_hamiltonian(dyn, r.controls, pg);
  const PairAnalysis a12 =
      analyse_pair(r.controls, TendonPair::k12, r.estimate_theta.accelerating, options.u_max);
  const PairAnalysis a34 =
      analyse_pair(r.controls, TendonPair::k34, r.estimate_phi.accelerating, options.u_max);
  const bool p34 = a34.saturated >= a12.saturated;
  r.bang_bang = p34 ? a34 : a12;
  r.other_pair = p34 ? a12 : a34;
  r.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace cosim
