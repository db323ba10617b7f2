// CareSolver on problems with known solutions (AI Memo 617 eq. 5.12 in general form).
#include "care_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "continuous_lyapunov.hpp"

namespace cosim {
namespace {

Eigen::MatrixXd M1(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

// Scalar CARE 2 a p - p^2 b^2 / r + q = 0: p = r (a + sqrt(a^2 + b^2 q / r)) / b^2.
TEST(RiccatiCare, ScalarClosedForm) {
  for (double a : {-3.0, -0.1, 0.0, 0.5, 4.0}) {
    const double b = 2.0, q = 3.0, r = 0.7;
    const CareSolution s = CareSolver(M1(a), M1(b), M1(q), M1(r)).solve();
    const double p = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
    std::printf("scalar a = %g: P = %.15g (closed form %.15g), residual %.2e\n", a, s.P(0, 0), p,
                s.residual);
    EXPECT_NEAR(s.P(0, 0), p, 1e-13 * p);
    EXPECT_NEAR(s.G(0, 0), b * p / r, 1e-12 * b * p / r);
    EXPECT_LT(s.residual, 1e-12);
    EXPECT_LT(s.closed_loop_eigenvalues(0).real(), 0.0);
  }
}

// Double integrator, Q = I, R = 1: P = [[sqrt 3, 1], [1, sqrt 3]], G = [1, sqrt 3].
TEST(RiccatiCare, DoubleIntegrator) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const CareSolution s =
      CareSolver(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1)).solve();
  const double r3 = std::sqrt(3.0);
  Eigen::MatrixXd P(2, 2);
  P << r3, 1, 1, r3;
  std::printf("double integrator: |P - P_exact| = %.2e, residual %.2e\n", (s.P - P).norm(),
              s.residual);
  EXPECT_LT((s.P - P).norm(), 1e-13);
  EXPECT_NEAR(s.G(0, 0), 1.0, 1e-13);
  EXPECT_NEAR(s.G(0, 1), r3, 1e-13);
  EXPECT_LT(s.residual, 1e-13);
}

// Bass's stabilizing gain for an arbitrary (controllable) system: with beta > max Re lambda(A),
// X solving (A + beta I) X + X (A + beta I)^T = 2 B R^-1 B^T is > 0 and G0 = R^-1 B^T X^-1
// makes A - B G0 Hurwitz. Used only to start the independent Kleinman iteration.
Eigen::MatrixXd bass_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                          const Eigen::MatrixXd& R) {
  const double beta = std::max(0.0, A.eigenvalues().real().maxCoeff()) + 1.0;
  const Eigen::MatrixXd Ab = A + beta * Eigen::MatrixXd::Identity(A.rows(), A.cols());
  // solve_continuous_lyapunov solves M^T X + X M + C = 0: take M = -Ab^T, C = 2 B R^-1 B^T.
  const Eigen::MatrixXd X =
      solve_continuous_lyapunov(-Ab.transpose(), 2.0 * B * R.llt().solve(B.transpose()));
  return R.llt().solve(B.transpose() * X.inverse());
}

// Random unstable but controllable systems: the sign-function + Newton solution equals the
// fixed point of the pure Kleinman iteration started from Bass's gain.
TEST(RiccatiCare, RandomSystemMatchesKleinmanFixedPoint) {
  std::mt19937 gen(617);
  std::normal_distribution<double> N(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 2 + trial % 7, m = 1 + trial % 3;
    Eigen::MatrixXd A(n, n), B(n, m), L(n, n), Rm(m, m);
    for (int i = 0; i < n * n; ++i) A.data()[i] = 1.5 * N(gen);
    for (int i = 0; i < n * m; ++i) B.data()[i] = N(gen);
    for (int i = 0; i < n * n; ++i) L.data()[i] = N(gen);
    for (int i = 0; i < m * m; ++i) Rm.data()[i] = N(gen);
    const Eigen::MatrixXd Q = L * L.transpose() / n;
    const Eigen::MatrixXd R = Rm * Rm.transpose() / m + 0.5 * Eigen::MatrixXd::Identity(m, m);
    const CareSolver care(A, B, Q, R);
    const CareSolution s = care.solve();
    const CareSolution k = care.kleinman(bass_gain(A, B, R), 200);
    const double diff = (s.P - k.P).norm() / k.P.norm();
    std::printf(
        "random n = %d m = %d: max Re lambda(A) = %+.3f, |P - P_kleinman|/|P| = %.2e, "
        "residual %.2e (relative %.2e), %d sign + %d Newton steps\n",
        n, m, A.eigenvalues().real().maxCoeff(), diff, s.residual, s.relative_residual,
        s.sign_iterations, s.newton_steps);
    EXPECT_LT(diff, 1e-10) << "trial " << trial;
    // Relative to the size of the terms: a few 1e-13 at worst for the ill-conditioned draws
    // (|P| ~ 1e3), where the Kronecker Lyapunov solve of the Newton step is at round-off too.
    EXPECT_LT(s.relative_residual, 1e-12) << "trial " << trial;
    EXPECT_LT((s.P - s.P.transpose()).norm(), 1e-12 * s.P.norm());
    EXPECT_GE(s.P.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), -1e-10 * s.P.norm());
    EXPECT_LT(s.closed_loop_eigenvalues.real().maxCoeff(), 0.0);
  }
}

// An uncontrollable unstable mode: no stabilizing solution; a clear error, no garbage.
TEST(RiccatiCare, UnstabilizableThrows) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 0, 1;
  const CareSolver care(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1));
  EXPECT_THROW(care.solve(), std::runtime_error);
}

TEST(RiccatiCare, RejectsBadInputs) {
  EXPECT_THROW(CareSolver(M1(1), M1(1), M1(1), M1(0.0)), std::invalid_argument);
  EXPECT_THROW(CareSolver(Eigen::MatrixXd::Identity(2, 2), M1(1), M1(1), M1(1)),
               std::invalid_argument);
}

TEST(RiccatiLyapunov, SolvesKnownEquation) {
  Eigen::MatrixXd A(2, 2), X(2, 2);
  A << -1, 2, 0, -3;
  X << 2, 0.5, 0.5, 1;
  const Eigen::MatrixXd C = -(A.transpose() * X + X * A);
  EXPECT_LT((solve_continuous_lyapunov(A, C) - X).norm(), 1e-14);
}

}  // namespace
}  // namespace cosim
