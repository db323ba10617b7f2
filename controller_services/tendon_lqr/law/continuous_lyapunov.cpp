#include "continuous_lyapunov.hpp"

#include <stdexcept>

namespace cosim {

Eigen::MatrixXd solve_continuous_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || C.rows() != n || C.cols() != n)
    throw std::invalid_argument("solve_continuous_lyapunov: A and C must be n x n");
  // Column-major vec: vec(A^T X) = (I (x) A^T) vec(X), vec(X A) = (A^T (x) I) vec(X).
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index j = 0; j < n; ++j) {
    L.block(j * n, j * n, n, n) += A.transpose();
    for (Eigen::Index i = 0; i < n; ++i) L.block(j * n, i * n, n, n).diagonal().array() += A(i, j);
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(L);
  if (!lu.isInvertible())
    throw std::runtime_error("solve_continuous_lyapunov: singular (two eigenvalues of A sum to 0)");
  const Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(C.data(), n * n);
  const Eigen::VectorXd x = lu.solve(-c);
  Eigen::MatrixXd X = Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
  if ((C - C.transpose()).norm() <= 1e-14 * C.norm()) X = 0.5 * (X + X.transpose()).eval();
  return X;
}

}  // namespace cosim
