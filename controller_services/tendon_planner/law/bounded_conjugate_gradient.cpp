#include "bounded_conjugate_gradient.hpp"

#include <algorithm>
#include <cmath>

#include "parabolic_line_search.hpp"

namespace cosim {
namespace {

ControlSequence step_and_truncate(const ControlSequence& u, const std::vector<PlanVec>& s,
                                  double alpha, double u_max) {
  ControlSequence out(u.size());
  for (std::size_t k = 0; k < u.size(); ++k) {
    for (std::size_t j = 0; j < 4; ++j) {
      out[k][j] = std::clamp(u[k][j] - alpha * s[k][j], 0.0, u_max);  // eq. (4.9), rule 3
    }
  }
  return out;
}

// w g of eq. (4.10) (see the header for the saturation decision).
std::vector<PlanVec> free_gradient(const ControlSequence& u, const std::vector<PlanVec>& g,
                                   double u_max) {
  std::vector<PlanVec> wg = g;
  for (std::size_t k = 0; k < u.size(); ++k) {
    for (std::size_t j = 0; j < 4; ++j) {
      const bool low = u[k][j] <= 0.0 && g[k][j] > 0.0;
      const bool high = u[k][j] >= u_max && g[k][j] < 0.0;
      if (low || high) wg[k][j] = 0.0;
    }
  }
  return wg;
}

double dot(const std::vector<PlanVec>& a, const std::vector<PlanVec>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (std::size_t j = 0; j < 4; ++j) s += a[k][j] * b[k][j];
  }
  return s;
}

double max_abs(const std::vector<PlanVec>& a) {
  double m = 0.0;
  for (const PlanVec& v : a) {
    for (double x : v) m = std::max(m, std::abs(x));
  }
  return m;
}

}  // namespace

bool within_terminal_tolerance(const PlanVec& e, const ConjugateGradientOptions& o) {
  return std::abs(e[0]) <= o.angle_tolerance && std::abs(e[1]) <= o.angle_tolerance &&
         std::abs(e[2]) <= o.rate_tolerance && std::abs(e[3]) <= o.rate_tolerance;
}

ConjugateGradientResult bounded_conjugate_gradient(const PlannerDynamics& dyn, const PlanVec& x0,
                                                   const PlanVec& xf, const PlanVec& q_diag,
                                                   ControlSequence u_initial,
                                                   const PlannerGrid& grid,
                                                   const ConjugateGradientOptions& opt) {
  ConjugateGradientResult r;
  for (PlanVec& v : u_initial) {
    for (double& x : v) x = std::clamp(x, 0.0, opt.u_max);
  }
  r.u = std::move(u_initial);
  PenaltyGradient pg = penalty_gradient(dyn, x0, xf, q_diag, r.u, grid);
  r.J = pg.J;
  r.e = pg.e;
  r.J_history.push_back(r.J);
  std::vector<PlanVec> s_prev, wg_prev;
  double wg_prev_norm2 = 0.0;
  // The trial step of the line search: the previous accepted alpha, or one that moves the
  // largest control by u_max / 2 when there is none.
  double alpha_last = 0.0;
  int cg_count = 0;
  for (int it = 1; it <= opt.max_iterations; ++it) {
    if (within_terminal_tolerance(r.e, opt)) break;
    const std::vector<PlanVec> wg = free_gradient(r.u, pg.g, opt.u_max);
    const double wg_norm2 = dot(wg, wg);
    if (!(wg_norm2 > 0.0)) break;  // stationary on the box: nothing left to do
    // Eq. (4.8) with w g (modification 2), or steepest descent (beta = 0).
    bool steepest = it <= opt.steepest_descent_iterations || s_prev.empty() ||
                    (opt.restart_every > 0 && cg_count >= opt.restart_every);
    std::vector<PlanVec> s = wg;
    if (!steepest) {
      const double beta = wg_norm2 / wg_prev_norm2;
      for (std::size_t k = 0; k < s.size(); ++k) {
        for (std::size_t j = 0; j < 4; ++j) {
          // Eq. (4.7), keeping saturated components at zero (modification 1).
          if (wg[k][j] != 0.0 || pg.g[k][j] == 0.0) s[k][j] += beta * s_prev[k][j];
        }
      }
      if (dot(pg.g, s) <= 0.0) s = wg, steepest = true;  // not a descent direction: restart
    }
    cg_count = steepest ? 0 : cg_count + 1;
    const double smax = max_abs(s);
    double trial = alpha_last > 0.0 ? alpha_last : 0.5 * opt.u_max / smax;
    auto J_of = [&](double a) {
      return terminal_penalty(
          [&] {
            const auto xs =
                integrate_states(dyn, x0, step_and_truncate(r.u, s, a, opt.u_max), grid);
            PlanVec e{};
            for (std::size_t i = 0; i < 4; ++i) e[i] = xs.back()[i] - xf[i];
            return e;
          }(),
          q_diag);
    };
    LineSearchResult ls = parabolic_line_search(J_of, r.J, trial);
    if (ls.alpha <= 0.0 && !steepest) {
      // The conjugate direction failed: retry along the free gradient.
      s = wg;
      trial = 0.5 * opt.u_max / max_abs(s);
      ls = parabolic_line_search(J_of, r.J, trial);
      cg_count = 0;
    }
    if (ls.alpha <= 0.0) break;  // no decrease along the gradient either: converged
    alpha_last = ls.alpha;
    r.u = step_and_truncate(r.u, s, ls.alpha, opt.u_max);
    pg = penalty_gradient(dyn, x0, xf, q_diag, r.u, grid);
    r.J = pg.J;
    r.e = pg.e;
    r.iterations = it;
    r.J_history.push_back(r.J);
    s_prev = std::move(s);
    wg_prev = wg;
    wg_prev_norm2 = wg_norm2;
    const std::size_t n = r.J_history.size();
    const std::size_t w = static_cast<std::size_t>(opt.stall_window);
    if (n > w && r.J_history[n - 1 - w] - r.J < opt.stall_fraction * r.J_history[n - 1 - w]) {
      break;
    }
  }
  r.reached = within_terminal_tolerance(r.e, opt);
  return r;
}

}  // namespace cosim
