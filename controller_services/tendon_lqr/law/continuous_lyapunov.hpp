#pragma once
// Continuous Lyapunov equation A^T X + X A + C = 0, the linear step of the Newton-Kleinman
// iteration for the algebraic Riccati equation (AI Memo 617 eq. 5.12; Kleinman 1968).
//
// Solved through its Kronecker form (I (x) A^T + A^T (x) I) vec(X) = -vec(C) with a full-pivot
// LU: O(n^6) work, exact to round-off, meant for the small systems of this project (n <= ~30;
// the tendon arm has n = 6). Unique solution iff no two eigenvalues of A sum to zero.

#include <Eigen/Dense>

namespace cosim {

// Throws std::invalid_argument on bad sizes, std::runtime_error when the equation is singular
// (lambda_i + lambda_j = 0 for some eigenvalues of A). The result is symmetrized when C is
// symmetric.
Eigen::MatrixXd solve_continuous_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

}  // namespace cosim
