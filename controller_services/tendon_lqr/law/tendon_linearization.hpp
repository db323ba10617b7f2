#pragma once
// Linearization of the full tendon-arm model about a set-point, AI Memo 617 eqs. (5.3)-(5.7):
// A = df/dx (x_f, u_f) (6x6), B = df/du (x_f, u_f) (6x4), x = (theta, phi, psi, theta_dot,
// phi_dot, psi_dot) in rad, rad/s; u = (I1..I4) in A.
//
// Method: central differences of TendonModel::evaluate().state_dot,
//   df/dx_j ~ (f(x + h e_j) - f(x - h e_j)) / (2h),
// with h = 1e-5 (rad or rad/s) by default. Why this is accurate:
//  * f is exactly affine in u (eq. 2.42: the currents enter only through K I_i / r in eq. B.6),
//    so B is exact up to round-off for any current step (1 A by default);
//  * at zero velocity f is a quadratic polynomial in the velocities (gyroscopic, Omega-dot and
//    J_m q_dot^T l'' q_dot terms) plus the linear B_m l_dot term, so the central difference in
//    the velocity columns is exact up to round-off as well;
//  * only the angle columns carry a truncation error, O(h^2 f''') ~ 1e-10 relative for
//    h = 1e-5 rad, against a round-off error ~ eps |f| / h ~ 1e-11 (tested: 1e-4, 1e-5 and
//    1e-6 agree to < 2e-9 relative).
// Valid inside one tendon-wrapping case (the geometry changes formula at omega + lambda = 3pi/4,
// appendix A); linearize() reports the case and whether x_f +- h stays in it.

#include <Eigen/Dense>

#include "tendon_model.hpp"

namespace cosim {

struct TendonLinearization {
  Eigen::Matrix<double, 6, 6> A;  // 1/s (velocity rows) and 1/s^2 (acceleration rows)
  Eigen::Matrix<double, 6, 4> B;  // rad/(s^2 A) in the acceleration rows, 0 in the first three
  TendonWrapping wrapping = TendonWrapping::kBothWrapped;  // case at x_f
  bool same_wrapping_in_stencil = true;  // false when x_f +- h crosses a wrapping boundary
};

struct TendonLinearizationOptions {
  double state_step = 1e-5;  // rad and rad/s
  double input_step = 1.0;   // A (f is affine in u: any step is exact)
};

// model must be the full (6-state) model. Throws std::invalid_argument for another model,
// TendonDomainError when x_f +- h leaves the domain (singular angle).
TendonLinearization linearize(const TendonModel& model, const TendonState& x_f,
                              const TendonCommand& u_f, const TendonLinearizationOptions& opt = {});

// The state vector of eq. (2.46) as an Eigen vector and back.
Eigen::Matrix<double, 6, 1> to_vector(const TendonState& x);
TendonState to_state(const Eigen::Matrix<double, 6, 1>& v);
Eigen::Vector4d to_vector(const TendonCommand& u);
TendonCommand to_command(const Eigen::Vector4d& v);

}  // namespace cosim
