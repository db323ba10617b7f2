#include "care_solver.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

#include "continuous_lyapunov.hpp"

namespace cosim {
namespace {

bool symmetric(const Eigen::MatrixXd& M) {
  return (M - M.transpose()).norm() <= 1e-12 * std::max(1.0, M.norm());
}

bool hurwitz(const Eigen::MatrixXd& M) { return M.eigenvalues().real().maxCoeff() < 0.0; }

}  // namespace

CareSolver::CareSolver(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd Q, Eigen::MatrixXd R)
    : A_(std::move(A)), B_(std::move(B)), Q_(std::move(Q)), R_(std::move(R)) {
  const Eigen::Index n = A_.rows();
  if (n == 0 || A_.cols() != n || B_.rows() != n || Q_.rows() != n || Q_.cols() != n ||
      R_.rows() != B_.cols() || R_.cols() != B_.cols() || B_.cols() == 0)
    throw std::invalid_argument("CareSolver: need A n x n, B n x m, Q n x n, R m x m");
  if (!symmetric(Q_) || !symmetric(R_))
    throw std::invalid_argument("CareSolver: Q and R must be symmetric");
  R_llt_.compute(R_);
  if (R_llt_.info() != Eigen::Success)
    throw std::invalid_argument("CareSolver: R must be positive definite");
  S_ = B_ * R_llt_.solve(B_.transpose());
  S_ = 0.5 * (S_ + S_.transpose()).eval();
}

Eigen::MatrixXd CareSolver::hamiltonian() const {
  const Eigen::Index n = A_.rows();
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << A_, -S_, -Q_, -A_.transpose();
  return H;
}

double CareSolver::residual(const Eigen::MatrixXd& P) const {
  return (A_.transpose() * P + P * A_ - P * S_ * P + Q_).norm();
}

Eigen::MatrixXd CareSolver::gain(const Eigen::MatrixXd& P) const {
  return R_llt_.solve(B_.transpose() * P);
}

Eigen::MatrixXd CareSolver::kleinman_step(const Eigen::MatrixXd& G) const {
  const Eigen::MatrixXd Acl = A_ - B_ * G;
  Eigen::MatrixXd C = Q_ + G.transpose() * R_ * G;
  C = 0.5 * (C + C.transpose()).eval();
  return solve_continuous_lyapunov(Acl, C);
}

CareSolution CareSolver::finish(Eigen::MatrixXd P, int sign_iterations, int newton_steps) const {
  CareSolution s;
  s.P = 0.5 * (P + P.transpose());
  s.G = gain(s.P);
  s.residual = residual(s.P);
  const double scale = Q_.norm() + 2.0 * A_.norm() * s.P.norm() + (s.P * S_ * s.P).norm();
  s.relative_residual = scale > 0.0 ? s.residual / scale : s.residual;
  s.sign_iterations = sign_iterations;
  s.newton_steps = newton_steps;
  s.closed_loop_eigenvalues = (A_ - B_ * s.G).eigenvalues();
  if (!(s.closed_loop_eigenvalues.real().maxCoeff() < 0.0))
    throw std::runtime_error("CareSolver: solution is not stabilizing (max Re lambda(A - B G) = " +
                             std::to_string(s.closed_loop_eigenvalues.real().maxCoeff()) + ")");
  return s;
}

CareSolution CareSolver::solve(const CareOptions& opt) const {
  const Eigen::Index n = A_.rows();
  const Eigen::Index n2 = 2 * n;
  // Step 1: sign(H) by the scaled Newton iteration.
  Eigen::MatrixXd Z = hamiltonian();
  int it = 0;
  bool converged = false;
  while (it < opt.max_sign_iterations) {
    ++it;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
    // log |det Z| from the LU factors (no overflow); a zero pivot means an eigenvalue at 0,
    // i.e. on the imaginary axis: no stabilizing solution.
    const Eigen::MatrixXd& LU = lu.matrixLU();
    double logdet = 0.0;
    for (Eigen::Index i = 0; i < n2; ++i) {
      const double d = std::abs(LU(i, i));
      if (!(d > 0.0) || !std::isfinite(d))
        throw std::runtime_error(
            "CareSolver: Hamiltonian has eigenvalues on the imaginary axis (sign iteration "
            "hit a singular matrix): (A, B) not stabilizable or (Q, A) not detectable");
      logdet += std::log(d);
    }
    const Eigen::MatrixXd Zi = lu.inverse();
    // Determinant scaling only while far from convergence (it would slow the final
    // quadratic phase down otherwise).
    const double c = converged ? 1.0 : std::exp(logdet / static_cast<double>(n2));
    const Eigen::MatrixXd Zn = 0.5 * (Z / c + c * Zi);
    const double change = (Zn - Z).lpNorm<1>() / Zn.lpNorm<1>();
    Z = Zn;
    if (!std::isfinite(change)) break;
    if (change < opt.sign_tolerance) break;
    if (change < 1e-2) converged = true;  // switch scaling off for the quadratic phase
  }
  if (!Z.allFinite() || it >= opt.max_sign_iterations)
    throw std::runtime_error("CareSolver: matrix sign iteration did not converge in " +
                             std::to_string(it) + " iterations");
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd lhs(n2, n), rhs(n2, n);
  lhs << Z.block(0, n, n, n), Z.block(n, n, n, n) + I;
  rhs << -(Z.block(0, 0, n, n) + I), -Z.block(n, 0, n, n);
  Eigen::MatrixXd P = lhs.colPivHouseholderQr().solve(rhs);
  P = 0.5 * (P + P.transpose()).eval();
  if (!P.allFinite()) throw std::runtime_error("CareSolver: sign-function solution is not finite");

  // Step 2: Newton-Kleinman refinement, each step kept only if the residual drops.
  double res = residual(P);
  int steps = 0;
  for (int k = 0; k < opt.max_newton_steps; ++k) {
    const Eigen::MatrixXd G = gain(P);
    if (!hurwitz(A_ - B_ * G)) break;
    Eigen::MatrixXd Pn;
    try {
      Pn = kleinman_step(G);
    } catch (const std::runtime_error&) {
      break;
    }
    const double rn = residual(Pn);
    if (!(rn < res)) break;
    P = Pn;
    res = rn;
    ++steps;
  }
  return finish(P, it, steps);
}

CareSolution CareSolver::kleinman(const Eigen::MatrixXd& G0, int max_iterations, double tol) const {
  if (G0.rows() != B_.cols() || G0.cols() != A_.rows())
    throw std::invalid_argument("CareSolver::kleinman: G0 must be m x n");
  if (!hurwitz(A_ - B_ * G0))
    throw std::invalid_argument("CareSolver::kleinman: A - B G0 is not Hurwitz");
  Eigen::MatrixXd P = kleinman_step(G0);
  int k = 1;
  for (; k < max_iterations; ++k) {
    const Eigen::MatrixXd Pn = kleinman_step(gain(P));
    const double change = (Pn - P).norm() / std::max(1.0, Pn.norm());
    P = Pn;
    if (change < tol) break;
  }
  return finish(P, 0, k);
}

}  // namespace cosim
