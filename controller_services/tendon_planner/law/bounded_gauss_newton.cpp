#include "bounded_gauss_newton.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace cosim {
namespace {

using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;

Vec4 to_eigen(const PlanVec& v) { return Vec4(v[0], v[1], v[2], v[3]); }

PlanVec terminal_error(const std::vector<PlanVec>& xs, const PlanVec& xf) {
  PlanVec e{};
  for (std::size_t i = 0; i < 4; ++i) e[i] = xs.back()[i] - xf[i];
  return e;
}

// The step subproblem of the header, solved through its dual. s[k] = de/du_k, lo/hi the step
// bounds per control, w = diag(Q). Returns d (N x 4).
ControlSequence solve_step(const std::vector<Mat4>& s, const Vec4& e, const Vec4& w, double mu,
                           const ControlSequence& lo, const ControlSequence& hi) {
  const std::size_t n = s.size();
  const Vec4 winv = w.cwiseInverse();
  ControlSequence d(n);
  // d(lambda) and the dual value g(lambda) (concave).
  auto primal = [&](const Vec4& lam, ControlSequence& out) {
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec4 v = s[k].transpose() * lam;
      for (std::size_t j = 0; j < 4; ++j) {
        const double dj = std::clamp(-v[static_cast<Eigen::Index>(j)] / mu, lo[k][j], hi[k][j]);
        out[k][j] = dj;
        sum += v[static_cast<Eigen::Index>(j)] * dj + 0.5 * mu * dj * dj;
      }
    }
    return -0.5 * lam.dot(winv.cwiseProduct(lam)) + lam.dot(e) + sum;
  };
  Vec4 lam = Vec4::Zero();
  double g = primal(lam, d);
  for (int it = 0; it < 50; ++it) {
    // Gradient (Danskin) and Hessian on the free set.
    Vec4 grad = -winv.cwiseProduct(lam) + e;
    Mat4 hess = -Mat4(winv.asDiagonal());
    for (std::size_t k = 0; k < n; ++k) {
      const Vec4 dk = to_eigen(d[k]);
      grad += s[k] * dk;
      const Vec4 v = s[k].transpose() * lam;
      for (Eigen::Index j = 0; j < 4; ++j) {
        const auto jj = static_cast<std::size_t>(j);
        const double free_value = -v[j] / mu;
        if (free_value > lo[k][jj] && free_value < hi[k][jj]) {
          hess -= (1.0 / mu) * s[k].col(j) * s[k].col(j).transpose();
        }
      }
    }
    if (grad.norm() <= 1e-14 * (1.0 + e.norm())) break;
    const Vec4 step = hess.ldlt().solve(-grad);
    if (!step.allFinite()) break;
    // Backtracking (Armijo) on the concave dual.
    double t = 1.0;
    ControlSequence d_try(n);
    bool moved = false;
    for (int bt = 0; bt < 30; ++bt, t *= 0.5) {
      const Vec4 lam_try = lam + t * step;
      const double g_try = primal(lam_try, d_try);
      if (g_try >= g + 1e-4 * t * grad.dot(step)) {
        moved = g_try > g;
        lam = lam_try, g = g_try, d.swap(d_try);
        break;
      }
    }
    if (!moved) break;
  }
  primal(lam, d);
  return d;
}

}  // namespace

std::vector<PlanMat> terminal_sensitivity(const PlannerDynamics& dyn, const ControlSequence& u,
                                          const std::vector<PlanVec>& x, const PlannerGrid& grid,
                                          double jacobian_step) {
  const std::size_t n = u.size();
  const double dt = grid.dt;
  std::vector<Mat4> phi(n), gamma(n);
  for (std::size_t k = 0; k < n; ++k) {
    PlanVec xm{};
    for (std::size_t i = 0; i < 4; ++i) xm[i] = 0.5 * (x[k][i] + x[k + 1][i]);
    Mat4 a = Mat4::Zero();
    const PlanVec f0 = dyn.f(xm, u[k]);
    for (std::size_t j = 0; j < 4; ++j) {
      PlanVec xp = xm;
      xp[j] += jacobian_step;
      const PlanVec fp = dyn.f(xp, u[k]);
      for (std::size_t i = 2; i < 4; ++i) {
        a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
            (fp[i] - f0[i]) / jacobian_step;
      }
    }
    a(0, 2) = 1.0;  // eq. (2.60): theta' = theta_dot, phi' = phi_dot
    a(1, 3) = 1.0;
    Mat4 b = Mat4::Zero();
    const PlanVec fz = dyn.f(xm, PlanVec{});
    for (std::size_t j = 0; j < 4; ++j) {
      PlanVec ej{};
      ej[j] = 1.0;
      const PlanVec fj = dyn.f(xm, ej);
      for (std::size_t i = 2; i < 4; ++i) {
        b(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = fj[i] - fz[i];
      }
    }
    // exp(A dt) and int_0^dt exp(A s) ds by their 4th-order series.
    const Mat4 ad = a * dt, ad2 = ad * ad, ad3 = ad2 * ad, ad4 = ad3 * ad;
    const Mat4 id = Mat4::Identity();
    phi[k] = id + ad + ad2 / 2.0 + ad3 / 6.0 + ad4 / 24.0;
    gamma[k] = dt * (id + ad / 2.0 + ad2 / 6.0 + ad3 / 24.0 + ad4 / 120.0) * b;
  }
  std::vector<PlanMat> out(n);
  Mat4 m = Mat4::Identity();  // de / dx_{k+1}
  for (std::size_t k = n; k-- > 0;) {
    const Mat4 sk = m * gamma[k];
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = 0; j < 4; ++j) {
        out[k][i][j] = sk(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      }
    }
    m = m * phi[k];
  }
  return out;
}

ConjugateGradientResult bounded_gauss_newton(const PlannerDynamics& dyn, const PlanVec& x0,
                                             const PlanVec& xf, const PlanVec& q_diag,
                                             ControlSequence u_initial, const PlannerGrid& grid,
                                             const ConjugateGradientOptions& tol,
                                             const GaussNewtonOptions& opt) {
  ConjugateGradientResult r;
  const double u_max = tol.u_max;
  for (PlanVec& v : u_initial) {
    for (double& x : v) x = std::clamp(x, 0.0, u_max);
  }
  r.u = std::move(u_initial);
  const std::size_t n = r.u.size();
  std::vector<PlanVec> xs = integrate_states(dyn, x0, r.u, grid);
  r.e = terminal_error(xs, xf);
  r.J = terminal_penalty(r.e, q_diag);
  r.J_history.push_back(r.J);
  if (!std::isfinite(r.J) || n == 0) return r;
  const Vec4 w = to_eigen(q_diag);
  double mu_rel = opt.mu_initial;
  ControlSequence lo(n), hi(n), u_try(n);
  std::vector<Mat4> s(n);
  for (int it = 1; it <= opt.max_iterations; ++it) {
    if (within_terminal_tolerance(r.e, tol)) break;
    const std::vector<PlanMat> sens = terminal_sensitivity(dyn, r.u, xs, grid, opt.jacobian_step);
    double scale = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      for (Eigen::Index i = 0; i < 4; ++i) {
        for (Eigen::Index j = 0; j < 4; ++j) {
          s[k](i, j) = sens[k][static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        }
      }
      scale = std::max(scale, (s[k].transpose() * w.asDiagonal() * s[k]).trace());
    }
    if (!(scale > 0.0)) break;
    const Vec4 e = to_eigen(r.e);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t j = 0; j < 4; ++j) lo[k][j] = -r.u[k][j], hi[k][j] = u_max - r.u[k][j];
    }
    bool accepted = false;
    while (mu_rel <= opt.mu_max) {
      const ControlSequence d = solve_step(s, e, w, mu_rel * scale, lo, hi);
      Vec4 lin = e;
      for (std::size_t k = 0; k < n; ++k) lin += s[k] * to_eigen(d[k]);
      const double j_lin = 0.5 * lin.dot(w.cwiseProduct(lin));
      for (std::size_t k = 0; k < n; ++k) {
        for (std::size_t j = 0; j < 4; ++j) {
          u_try[k][j] = std::clamp(r.u[k][j] + d[k][j], 0.0, u_max);
        }
      }
      std::vector<PlanVec> xs_try = integrate_states(dyn, x0, u_try, grid);
      const PlanVec e_try = terminal_error(xs_try, xf);
      const double j_try = terminal_penalty(e_try, q_diag);
      if (j_try < r.J) {
        const double predicted = r.J - j_lin;
        const double ratio = predicted > 0.0 ? (r.J - j_try) / predicted : 0.0;
        if (ratio > 0.75) mu_rel = std::max(mu_rel / 4.0, 1e-12);
        if (ratio < 0.25) mu_rel *= 4.0;
        r.u = u_try;
        xs = std::move(xs_try);
        r.e = e_try;
        r.J = j_try;
        accepted = true;
        break;
      }
      mu_rel *= 8.0;
    }
    if (!accepted) break;  // no decrease even for tiny steps: a (local) minimum of J
    r.iterations = it;
    r.J_history.push_back(r.J);
    const std::size_t h = r.J_history.size();
    const auto win = static_cast<std::size_t>(opt.stall_window);
    if (!within_terminal_tolerance(r.e, tol) && h > win &&
        r.J_history[h - 1 - win] - r.J < opt.stall_fraction * r.J_history[h - 1 - win]) {
      break;
    }
  }
  r.reached = within_terminal_tolerance(r.e, tol);
  return r;
}

}  // namespace cosim
