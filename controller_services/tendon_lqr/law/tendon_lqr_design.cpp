#include "tendon_lqr_design.hpp"

#include <algorithm>
#include <complex>
#include <vector>

namespace cosim {

TendonLqrDesign design_tendon_lqr(const TendonModel& model, const TendonJointSetpoint& sp,
                                  const TendonLqrOptions& opt) {
  TendonLqrDesign d;
  d.joint = sp;
  d.polar = to_polar(sp);
  d.steady = steady_state_control(model, sp, opt.k);
  TendonState x_f;  // x_f = (theta_f, phi_f, psi_f, 0, 0, 0), section 5.4
  x_f.theta = sp.theta;
  x_f.phi = sp.phi;
  x_f.psi = sp.psi;
  d.linear = linearize(model, x_f, d.steady.u_f, opt.linearization);

  const Eigen::MatrixXd Q = opt.q_diag.asDiagonal();
  const Eigen::MatrixXd R = opt.rho * Eigen::Matrix4d::Identity();
  const CareSolver care(d.linear.A, d.linear.B, Q, R);
  const CareSolution s = care.solve(opt.care);
  d.P = s.P;
  d.G = s.G;
  d.riccati_residual = s.residual;
  d.riccati_relative_residual = s.relative_residual;
  // Sorted by real part (slowest first) for a stable, readable order.
  std::vector<std::complex<double>> ev(s.closed_loop_eigenvalues.data(),
                                       s.closed_loop_eigenvalues.data() + 6);
  std::sort(ev.begin(), ev.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() < b.imag();
  });
  for (int i = 0; i < 6; ++i) d.closed_loop_eigenvalues(i) = ev[static_cast<std::size_t>(i)];
  return d;
}

}  // namespace cosim
