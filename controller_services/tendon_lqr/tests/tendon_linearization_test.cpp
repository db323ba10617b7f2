// Linearization (eq. 5.5) by central differences, and the structure of the LQR design.
#include "tendon_linearization.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "full_tendon_model.hpp"
#include "tendon_lqr_design.hpp"
#include "tendon_steady_state.hpp"

namespace cosim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TendonState rest(const TendonJointSetpoint& sp) {
  TendonState x;
  x.theta = sp.theta;
  x.phi = sp.phi;
  x.psi = sp.psi;
  return x;
}

// The stated step (1e-5) against a 10x larger and a 10x smaller one: the central difference
// is converged to ~1e-8 relative, far below the 0.5 % tolerance of the reference tables.
TEST(TendonLqrLinearization, StepSizeConverged) {
  const FullTendonModel model;
  for (const TendonPolarSetpoint p :
       {TendonPolarSetpoint{0, 0, 0}, TendonPolarSetpoint{30 * kDeg, 45 * kDeg, 20 * kDeg},
        TendonPolarSetpoint{45 * kDeg, 67.5 * kDeg, 0}}) {
    const TendonJointSetpoint sp = to_joint(p);
    const TendonCommand u = steady_state_control(model, sp).u_f;
    const TendonLinearization l0 = linearize(model, rest(sp), u);
    const TendonLinearization l1 = linearize(model, rest(sp), u, {1e-4, 0.5});
    const TendonLinearization l2 = linearize(model, rest(sp), u, {1e-6, 2.0});
    const double d1 = (l0.A - l1.A).norm() / l0.A.norm();
    const double d2 = (l0.A - l2.A).norm() / l0.A.norm();
    std::printf(
        "alpha %.0f beta %.1f psi %.0f: |A(1e-5) - A(1e-4)|/|A| = %.2e, "
        "|A(1e-5) - A(1e-6)|/|A| = %.2e, |dB| = %.2e\n",
        p.alpha / kDeg, p.beta / kDeg, p.psi / kDeg, d1, d2, (l0.B - l1.B).norm());
    EXPECT_LT(d1, 1e-7);
    EXPECT_LT(d2, 1e-7);
    EXPECT_LT((l0.B - l1.B).norm(), 1e-9 * l0.B.norm());  // f is affine in u
    EXPECT_TRUE(l0.same_wrapping_in_stencil);
    // Kinematic rows: d(theta, phi, psi)/dt = (theta_dot, phi_dot, psi_dot).
    EXPECT_LT((l0.A.topLeftCorner<3, 3>().norm()), 1e-12);
    EXPECT_LT(((l0.A.topRightCorner<3, 3>() - Eigen::Matrix3d::Identity()).norm()), 1e-9);
    EXPECT_LT(l0.B.topRows<3>().norm(), 1e-12);
  }
}

// The linear model predicts the nonlinear one for a small perturbation (second order error).
TEST(TendonLqrLinearization, PredictsSmallPerturbations) {
  const FullTendonModel model;
  const TendonJointSetpoint sp = to_joint({30 * kDeg, 45 * kDeg, 0});
  const TendonCommand u = steady_state_control(model, sp).u_f;
  const TendonLinearization l = linearize(model, rest(sp), u);
  Eigen::Matrix<double, 6, 1> dx;
  dx << 1e-4, -2e-4, 3e-4, 1e-3, -1e-3, 2e-3;
  const Eigen::Vector4d du(0.01, -0.02, 0.015, 0.0);
  const Eigen::Matrix<double, 6, 1> f = to_vector(
      model.evaluate(to_state(to_vector(rest(sp)) + dx), to_command(to_vector(u) + du)).state_dot);
  const Eigen::Matrix<double, 6, 1> lin = l.A * dx + l.B * du;
  EXPECT_LT((f - lin).norm(), 1e-3 * lin.norm());
}

// Symmetry theta -> -theta, phi -> -phi (rotation by pi about the vertical, tendons 1 <-> 2,
// 3 <-> 4): G(III) is G(I) with rows 1-2 and 3-4 exchanged and all signs changed except in
// columns 3 and 6, as the memo states under table 6-3; likewise IV from II.
TEST(TendonLqrLinearization, QuadrantSymmetryOfGains) {
  const FullTendonModel model;
  for (double b : {45.0, 135.0}) {
    const TendonLqrDesign d1 = design_tendon_lqr(model, to_joint({30 * kDeg, b * kDeg, 0}));
    const TendonLqrDesign d3 =
        design_tendon_lqr(model, to_joint({30 * kDeg, (b + 180.0) * kDeg, 0}));
    Eigen::Matrix<double, 4, 6> mirrored;
    const int swap[4] = {1, 0, 3, 2};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 6; ++j)
        mirrored(i, j) = (j == 2 || j == 5 ? 1.0 : -1.0) * d1.G(swap[i], j);
    EXPECT_LT((d3.G - mirrored).norm(), 1e-6 * d1.G.norm()) << "beta " << b;
  }
}

TEST(TendonLqrLinearization, DesignIsStableWithSmallResidual) {
  const TendonLqrDesign d =
      design_tendon_lqr(FullTendonModel{}, to_joint({30 * kDeg, 45 * kDeg, 0}));
  EXPECT_LT(d.closed_loop_eigenvalues.real().maxCoeff(), 0.0);
  EXPECT_LT(d.riccati_relative_residual, 1e-12);
  std::printf("Riccati residual at figure 4-1 target: %.3e (relative %.3e)\n", d.riccati_residual,
              d.riccati_relative_residual);
}

}  // namespace
}  // namespace cosim
