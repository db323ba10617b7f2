#pragma once
// Continuous algebraic Riccati equation (CARE) of the linear regulator, AI Memo 617 eqs.
// (5.9)-(5.12):
//   0 = A^T P + P A - P B R^-1 B^T P + Q,   G = R^-1 B^T P   (u = -G x, eq. 5.10),
// for the stabilizing solution P = P^T >= 0 (A - B G Hurwitz). Eigen has no CARE solver.
//
// Method (Roberts 1971 / Byers 1987; Kleinman 1968):
//  1. Matrix sign function of the Hamiltonian H = [A, -S; -Q, -A^T], S = B R^-1 B^T, by the
//     Newton iteration Z <- (Z / c + c Z^-1) / 2 with determinant scaling c = |det Z|^(1/2n).
//     Its stable invariant subspace is range [I; P], so (W + I) [I; P] = 0 for W = sign(H):
//     P is the least-squares solution of [W12; W22 + I] P = -[W11 + I; W21].
//  2. Newton-Kleinman refinement: with G_k = R^-1 B^T P_k, solve the Lyapunov equation
//     (A - B G_k)^T P + P (A - B G_k) + Q + G_k^T R G_k = 0; each step is accepted only if it
//     lowers the residual (quadratic convergence from the already close sign-function P).
// Requirements: (A, B) stabilizable, (Q^1/2, A) detectable, R = R^T > 0 (otherwise H has
// eigenvalues on the imaginary axis and the sign iteration fails: std::runtime_error).
//
// The residual reported everywhere is the Frobenius norm ||A^T P + P A - P S P + Q||_F.

#include <Eigen/Dense>

namespace cosim {

struct CareOptions {
  int max_sign_iterations = 100;
  double sign_tolerance = 1e-12;  // relative change ||Z_k+1 - Z_k||_1 / ||Z_k+1||_1
  int max_newton_steps = 5;       // Newton-Kleinman refinement steps after the sign function
};

struct CareSolution {
  Eigen::MatrixXd P;               // stabilizing solution, symmetric n x n
  Eigen::MatrixXd G;               // R^-1 B^T P, m x n (eq. 5.11)
  double residual = 0.0;           // ||A^T P + P A - P S P + Q||_F
  double relative_residual = 0.0;  // residual / (||Q|| + 2 ||A|| ||P|| + ||P S P||), Frobenius
  int sign_iterations = 0;         // used by step 1 (0 when solved by kleinman())
  int newton_steps = 0;            // accepted Newton-Kleinman steps
  Eigen::VectorXcd closed_loop_eigenvalues;  // of A - B G, all with negative real part
};

class CareSolver {
 public:
  // Throws std::invalid_argument on inconsistent sizes, non-symmetric Q or R, or R not
  // positive definite.
  CareSolver(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd Q, Eigen::MatrixXd R);

  // Sign function + Newton-Kleinman. Throws std::runtime_error when no stabilizing solution
  // is found (imaginary-axis Hamiltonian eigenvalues, non-convergence, unstable result).
  CareSolution solve(const CareOptions& opt = {}) const;

  // Pure Newton-Kleinman from a stabilizing gain G0 (A - B G0 Hurwitz), iterated until the
  // relative change of P is below tol or max_iterations: the "Kleinman fixed point".
  CareSolution kleinman(const Eigen::MatrixXd& G0, int max_iterations = 100,
                        double tol = 1e-14) const;

  double residual(const Eigen::MatrixXd& P) const;
  Eigen::MatrixXd gain(const Eigen::MatrixXd& P) const;  // R^-1 B^T P
  Eigen::MatrixXd hamiltonian() const;                   // [A, -S; -Q, -A^T]

 private:
  CareSolution finish(Eigen::MatrixXd P, int sign_iterations, int newton_steps) const;
  Eigen::MatrixXd kleinman_step(const Eigen::MatrixXd& G) const;

  Eigen::MatrixXd A_, B_, Q_, R_, S_;
  Eigen::LLT<Eigen::MatrixXd> R_llt_;
};

}  // namespace cosim
