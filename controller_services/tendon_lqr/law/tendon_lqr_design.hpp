#pragma once
// The regulator design of AI Memo 617 chapter 5 for one set-point: steady-state control u_f
// (section 5.4, eqs. 5.1, 5.14), linearization A, B (eq. 5.5) of the full model, and the LQR
// gain G = R^-1 B^T P (eqs. 5.9-5.12) with Q = diag(1, 1, 1, 0, 0, 0) (positions only, section
// 5.3) and R = rho I (rho = 0.2, section 5.3). These are the numbers of tables 6-1 to 6-3.
//
// Units: x in rad, rad/s; u in A; G in A/rad and A s/rad.

#include <Eigen/Dense>

#include "care_solver.hpp"
#include "tendon_linearization.hpp"
#include "tendon_model.hpp"
#include "tendon_setpoint.hpp"
#include "tendon_steady_state.hpp"

namespace cosim {

struct TendonLqrOptions {
  double k = 7.0;    // A, sum of the steady-state currents (eq. 5.14)
  double rho = 0.2;  // R = rho I (section 5.3)
  Eigen::Matrix<double, 6, 1> q_diag = (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, 0, 0, 0)
                                           .finished();  // Q = diag(q_diag), section 5.3
  TendonLinearizationOptions linearization{};
  CareOptions care{};
};

struct TendonLqrDesign {
  TendonJointSetpoint joint;   // rad
  TendonPolarSetpoint polar;   // rad, the same set-point in figure 2-4's angles
  TendonSteadyState steady;    // u_f (A)
  TendonLinearization linear;  // A, B
  Eigen::Matrix<double, 6, 6> P;
  Eigen::Matrix<double, 4, 6> G;  // u = u_f - G dx (eq. 6.3)
  double riccati_residual = 0.0;  // ||A^T P + P A - P B R^-1 B^T P + Q||_F
  double riccati_relative_residual = 0.0;
  Eigen::Matrix<std::complex<double>, 6, 1> closed_loop_eigenvalues;  // of A - B G, 1/s
};

// Throws what steady_state_control(), linearize() and CareSolver::solve() throw.
TendonLqrDesign design_tendon_lqr(const TendonModel& model, const TendonJointSetpoint& sp,
                                  const TendonLqrOptions& opt = {});

}  // namespace cosim
