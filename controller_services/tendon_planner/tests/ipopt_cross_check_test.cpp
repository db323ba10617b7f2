// T_min cross-checked by an independent method: a direct transcription of the free-final-time
// problem of chapter 3 (eqs. 3.1-3.4, bounds 3.16) solved by Ipopt (interior point, with a
// limited-memory Hessian), against the planner's T_min (both methods of
// time_optimal_planner.hpp). Same reduced model (eq. 2.60) and the same RK4 cell map; nothing
// else is shared (no costate, no penalty, no N search).
//
// Transcription: N cells of equal, variable length T / N (N = the planner's T_min in 5 ms
// cells), piecewise-constant controls u_k in [0, u_max]^4, states x_0..x_N as variables with
// x_0 = 0 and x_N = (theta_f, phi_f, 0, 0) fixed by their bounds, the defects
// x_{k+1} - Phi(x_k, u_k, T / N) = 0 (Phi: RK4, 2 substeps, as the planner), minimise T.
// Constraint Jacobian by forward differences of Phi (9 columns per cell).
//
// What agreement means: the planner's N cells of 5 ms reach x_f within its tolerance and
// N - 1 cells do not, so the continuous optimum with N equal cells should satisfy
// (N - 1) dt < T* <= N dt, i.e. N = ceil(T* / dt) (asserted with 1e-4 s slack at the top, for
// the planner's terminal tolerance). Measured: T* = 44.44, 46.95, 55.44, 45.10 cells for the
// four targets below, the fast method's T_min 45, 47, 56, 46; the memo CG procedure's 45, 48,
// 56, 46 (its 48 for the theta-limited target is the CG stalling at N = 47, see
// planner_figure41_test.cpp).

#include <gtest/gtest.h>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <cmath>
#include <cstdio>

#include "planner_dynamics.hpp"
#include "time_optimal_planner.hpp"

namespace cosim {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class MinTimeTranscription : public Ipopt::TNLP {
 public:
  MinTimeTranscription(double theta_f, double phi_f, int n, double t_guess, double u_max)
      : xf_{theta_f, phi_f, 0.0, 0.0}, n_(n), t_guess_(t_guess), u_max_(u_max) {}

  double t_opt = 0.0;
  bool solved = false;

  // Variable layout: [T, x_0 .. x_N (4 each), u_0 .. u_{N-1} (4 each)].
  Index ix(int k, int i) const { return 1 + 4 * k + i; }
  Index iu(int k, int j) const { return 1 + 4 * (n_ + 1) + 4 * k + j; }

  PlanVec phi(const PlanVec& x, const PlanVec& u, double cell) const {
    const double h = cell / 2.0;
    PlanVec y = x;
    for (int s = 0; s < 2; ++s) {
      auto add = [](const PlanVec& a, double c, const PlanVec& b) {
        return PlanVec{a[0] + c * b[0], a[1] + c * b[1], a[2] + c * b[2], a[3] + c * b[3]};
      };
      const PlanVec k1 = dyn_.f(y, u), k2 = dyn_.f(add(y, h / 2, k1), u);
      const PlanVec k3 = dyn_.f(add(y, h / 2, k2), u), k4 = dyn_.f(add(y, h, k3), u);
      for (int i = 0; i < 4; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    return y;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = 1 + 4 * (n_ + 1) + 4 * n_;
    m = 4 * n_;
    nnz_jac = 40 * n_;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) xl[i] = -1e19, xu[i] = 1e19;
    xl[0] = 0.2 * t_guess_, xu[0] = 3.0 * t_guess_;
    for (int i = 0; i < 4; ++i) {
      xl[ix(0, i)] = xu[ix(0, i)] = 0.0;
      xl[ix(n_, i)] = xu[ix(n_, i)] = xf_[i];
    }
    for (int k = 0; k < n_; ++k) {
      for (int j = 0; j < 4; ++j) xl[iu(k, j)] = 0.0, xu[iu(k, j)] = u_max_;
      // |theta|, |phi| < pi/2 (the reduced model's domain, note after eq. 2.62).
      if (k > 0) {
        for (int i = 0; i < 2; ++i) xl[ix(k, i)] = -1.4, xu[ix(k, i)] = 1.4;
      }
    }
    for (Index i = 0; i < m; ++i) gl[i] = gu[i] = 0.0;
    return true;
  }

  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    x[0] = t_guess_;
    for (int k = 0; k <= n_; ++k) {
      const double s = static_cast<double>(k) / n_;
      for (int i = 0; i < 4; ++i) x[ix(k, i)] = s * xf_[i];
    }
    for (int k = 0; k < n_; ++k) {
      for (int j = 0; j < 4; ++j) x[iu(k, j)] = 0.5 * u_max_;
    }
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    obj = x[0];
    return true;
  }
  bool eval_grad_f(Index n, const Number*, bool, Number* g) override {
    for (Index i = 0; i < n; ++i) g[i] = 0.0;
    g[0] = 1.0;
    return true;
  }

  PlanVec xk(const Number* z, int k) const {
    return {z[ix(k, 0)], z[ix(k, 1)], z[ix(k, 2)], z[ix(k, 3)]};
  }
  PlanVec uk(const Number* z, int k) const {
    return {z[iu(k, 0)], z[iu(k, 1)], z[iu(k, 2)], z[iu(k, 3)]};
  }

  bool eval_g(Index, const Number* z, bool, Index, Number* g) override {
    const double cell = z[0] / n_;
    for (int k = 0; k < n_; ++k) {
      const PlanVec y = phi(xk(z, k), uk(z, k), cell);
      for (int i = 0; i < 4; ++i) g[4 * k + i] = y[i] - z[ix(k + 1, i)];
    }
    return true;
  }

  bool eval_jac_g(Index, const Number* z, bool, Index, Index, Index* row, Index* col,
                  Number* val) override {
    Index e = 0;
    if (val == nullptr) {
      for (int k = 0; k < n_; ++k) {
        for (int i = 0; i < 4; ++i) {
          const Index r = 4 * k + i;
          row[e] = r, col[e++] = 0;
          for (int j = 0; j < 4; ++j) row[e] = r, col[e++] = ix(k, j);
          for (int j = 0; j < 4; ++j) row[e] = r, col[e++] = iu(k, j);
          row[e] = r, col[e++] = ix(k + 1, i);
        }
      }
      return true;
    }
    const double cell = z[0] / n_;
    for (int k = 0; k < n_; ++k) {
      const PlanVec x = xk(z, k), u = uk(z, k);
      const PlanVec y0 = phi(x, u, cell);
      double d[9][4];
      const double ht = 1e-7 * cell;
      const PlanVec yt = phi(x, u, cell + ht);
      for (int i = 0; i < 4; ++i) d[0][i] = (yt[i] - y0[i]) / ht / n_;  // d/dT = d/dcell / N
      for (int j = 0; j < 4; ++j) {
        PlanVec xp = x;
        xp[j] += 1e-7;
        const PlanVec y = phi(xp, u, cell);
        for (int i = 0; i < 4; ++i) d[1 + j][i] = (y[i] - y0[i]) / 1e-7;
        PlanVec up = u;
        up[j] += 1e-6;
        const PlanVec yu = phi(x, up, cell);
        for (int i = 0; i < 4; ++i) d[5 + j][i] = (yu[i] - y0[i]) / 1e-6;
      }
      for (int i = 0; i < 4; ++i) {
        for (int c = 0; c < 9; ++c) val[e++] = d[c][i];
        val[e++] = -1.0;
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* z, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solved = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    t_opt = z[0];
  }

 private:
  PlannerDynamics dyn_;
  PlanVec xf_;
  int n_;
  double t_guess_, u_max_;
};

double ipopt_min_time(double theta_f, double phi_f, int n, double t_guess, double u_max) {
  Ipopt::SmartPtr<MinTimeTranscription> nlp =
      new MinTimeTranscription(theta_f, phi_f, n, t_guess, u_max);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", 1e-9);
  app->Options()->SetIntegerValue("max_iter", 3000);
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  if (app->Initialize() != Ipopt::Solve_Succeeded) return NAN;
  app->OptimizeTNLP(nlp);
  return nlp->solved ? nlp->t_opt : NAN;
}

TEST(TendonPlannerIpopt, MinimumTimeAgreesWithTheDirectTranscription) {
  struct Target {
    double theta, phi;
  };
  // Figure 4-1, the theta-limited case, a phi-only move and a large quadrant-II move.
  for (const Target t :
       {Target{0.3614, 0.3876}, Target{0.5, 0.1}, Target{0.0, 0.5236}, Target{0.45, -0.4}}) {
    const PlanResult fast = plan_time_optimal(t.theta, t.phi);
    PlannerOptions memo_o;
    memo_o.method = PlannerMethod::kMemoConjugateGradient;
    const PlanResult memo = plan_time_optimal(t.theta, t.phi, memo_o);
    ASSERT_TRUE(fast.reached);
    const double dt = fast.dt;
    const double t_star = ipopt_min_time(t.theta, t.phi, fast.steps, fast.t_min, fast.u_max);
    std::printf(
        "  (%.4f, %.4f): T_min fast %d cells = %.3f s, memo %d cells = %.3f s; Ipopt "
        "T* = %.4f s = %.2f cells\n",
        t.theta, t.phi, fast.steps, fast.t_min, memo.steps, memo.t_min, t_star, t_star / dt);
    ASSERT_TRUE(std::isfinite(t_star));
    EXPECT_GT(t_star, (fast.steps - 1) * dt);
    EXPECT_LE(t_star, fast.steps * dt + 1e-4);
    EXPECT_GE(memo.steps, fast.steps);
  }
}

}  // namespace
}  // namespace cosim
