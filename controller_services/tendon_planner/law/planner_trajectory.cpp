#include "planner_trajectory.hpp"

#include <cmath>
#include <limits>

namespace cosim {
namespace {

PlanVec axpy(const PlanVec& x, double a, const PlanVec& y) {
  return {x[0] + a * y[0], x[1] + a * y[1], x[2] + a * y[2], x[3] + a * y[3]};
}

// y += M^T v.
void add_transpose_times(PlanVec& y, const PlanMat& m, const PlanVec& v) {
  for (std::size_t j = 0; j < 4; ++j) {
    double s = 0.0;
    for (std::size_t i = 0; i < 4; ++i) s += m[i][j] * v[i];
    y[j] += s;
  }
}

struct Rk4Stages {
  std::array<PlanVec, 4> y;  // stage points
  std::array<PlanVec, 4> k;  // stage slopes
};

Rk4Stages rk4_stages(const PlannerDynamics& dyn, const PlanVec& x, const PlanVec& u, double h) {
  Rk4Stages s;
  s.y[0] = x;
  s.k[0] = dyn.f(s.y[0], u);
  s.y[1] = axpy(x, 0.5 * h, s.k[0]);
  s.k[1] = dyn.f(s.y[1], u);
  s.y[2] = axpy(x, 0.5 * h, s.k[1]);
  s.k[2] = dyn.f(s.y[2], u);
  s.y[3] = axpy(x, h, s.k[2]);
  s.k[3] = dyn.f(s.y[3], u);
  return s;
}

PlanVec rk4_combine(const PlanVec& x, const Rk4Stages& s, double h) {
  PlanVec out{};
  for (std::size_t i = 0; i < 4; ++i) {
    out[i] = x[i] + h / 6.0 * (s.k[0][i] + 2.0 * s.k[1][i] + 2.0 * s.k[2][i] + s.k[3][i]);
  }
  return out;
}

bool finite(const PlanVec& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3]);
}

}  // namespace

std::vector<PlanVec> integrate_states(const PlannerDynamics& dyn, const PlanVec& x0,
                                      const ControlSequence& u, const PlannerGrid& grid) {
  const double h = grid.dt / grid.substeps;
  std::vector<PlanVec> x(u.size() + 1);
  x[0] = x0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    PlanVec xs = x[k];
    for (int s = 0; s < grid.substeps && finite(xs); ++s) {
      xs = rk4_combine(xs, rk4_stages(dyn, xs, u[k], h), h);
    }
    if (!finite(xs)) xs.fill(std::numeric_limits<double>::quiet_NaN());
    x[k + 1] = xs;
  }
  return x;
}

double terminal_penalty(const PlanVec& e, const PlanVec& q_diag) {
  if (!finite(e)) return std::numeric_limits<double>::infinity();
  double j = 0.0;
  for (std::size_t i = 0; i < 4; ++i) j += 0.5 * q_diag[i] * e[i] * e[i];
  return j;
}

PenaltyGradient penalty_gradient(const PlannerDynamics& dyn, const PlanVec& x0, const PlanVec& xf,
                                 const PlanVec& q_diag, const ControlSequence& u,
                                 const PlannerGrid& grid) {
  PenaltyGradient r;
  const std::size_t n = u.size();
  const double h = grid.dt / grid.substeps;
  r.x = integrate_states(dyn, x0, u, grid);
  for (std::size_t i = 0; i < 4; ++i) r.e[i] = r.x[n][i] - xf[i];
  r.J = terminal_penalty(r.e, q_diag);
  r.p.assign(n + 1, PlanVec{});
  r.g.assign(n, PlanVec{});
  if (!std::isfinite(r.J)) return r;
  // Eq. (4.4): p(t_f) = dK/dx = Q e.
  for (std::size_t i = 0; i < 4; ++i) r.p[n][i] = q_diag[i] * r.e[i];

  std::vector<PlanVec> sub(static_cast<std::size_t>(grid.substeps));
  for (std::size_t k = n; k-- > 0;) {
    // Recompute the substep start points of cell k (cheaper to store nothing but x_k).
    sub[0] = r.x[k];
    for (std::size_t s = 1; s < sub.size(); ++s) {
      sub[s] = rk4_combine(sub[s - 1], rk4_stages(dyn, sub[s - 1], u[k], h), h);
    }
    PlanVec lam = r.p[k + 1];
    PlanVec gu{};
    for (std::size_t s = sub.size(); s-- > 0;) {
      const Rk4Stages st = rk4_stages(dyn, sub[s], u[k], h);
      // Reverse sweep of x+ = x + h/6 (k1 + 2 k2 + 2 k3 + k4), k_i = f(y_i, u),
      // y1 = x, y2 = x + h/2 k1, y3 = x + h/2 k2, y4 = x + h k3.
      std::array<PlanVec, 4> kbar{};
      constexpr double c[4] = {1.0, 2.0, 2.0, 1.0};
      constexpr double a[4] = {0.0, 0.5, 0.5, 1.0};  // y_i = x + a_i h k_{i-1}
      for (std::size_t i = 0; i < 4; ++i) {
        for (std::size_t m = 0; m < 4; ++m) kbar[i][m] = h / 6.0 * c[i] * lam[m];
      }
      PlanVec xbar = lam;
      for (std::size_t i = 4; i-- > 0;) {
        PlanVec ybar{};
        add_transpose_times(ybar, dyn.dfdx(st.y[i], u[k]), kbar[i]);
        add_transpose_times(gu, dyn.dfdu(st.y[i]), kbar[i]);
        for (std::size_t m = 0; m < 4; ++m) xbar[m] += ybar[m];
        if (i > 0) {
          for (std::size_t m = 0; m < 4; ++m) kbar[i - 1][m] += a[i] * h * ybar[m];
        }
      }
      lam = xbar;
    }
    r.p[k] = lam;
    r.g[k] = gu;
  }
  return r;
}

}  // namespace cosim
