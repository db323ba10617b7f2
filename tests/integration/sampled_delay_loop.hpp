#pragma once
// An independent computation of the sampled-data loop that tendon_delay.yaml runs: the tendon
// arm linearised at the set-point, dx' = A dx + B du (AI Memo 617 chapter 5), an exact
// zero-order hold of step h, the regulator du_k = -G dx_k^meas (eq. 6.3, without the 0..u_max
// clamp) and a transport delay tau = D h + f (0 <= f < h) in the sensor or in the actuator.
// Discretised exactly with matrix exponentials, so nothing of the co-simulation (CVODE, DDS, the
// channel code) is shared with it:
//
//   Gamma(t) = int_0^t e^{As} ds B     (the top-right block of exp([[A, B], [0, 0]] t))
//   actuator:  over [t_k, t_k + f) u_{k-D-1} acts, over [t_k + f, t_{k+1}) u_{k-D}:
//              dx_{k+1} = e^{Ah} dx_k + e^{A(h-f)} Gamma(f) du_{k-D-1} + Gamma(h-f) du_{k-D}
//              (du_j = du_0 for j < 0: the first command acts before it arrives)
//   sensor:    meas_k = x(t_k - tau) = z_{k-D} with z_m = x(t_m - f) = e^{A(h-f)} dx_{m-1} +
//              Gamma(h-f) du_{m-1} (z_m = dx_m when f = 0), and x(0) while t_k < tau
//
// The closed loop is a linear map of a finite state (dx_k and the commands in flight), so its
// spectral radius gives the stability boundary in tau; the two placements have the same one
// (the loop gain e^{-s tau} G (sI - A)^{-1} B is the same wherever the delay sits, and the
// sampling grids differ only by a shift).
#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

namespace cosim::testing {

enum class DelayPlace { sensor, actuator };

class SampledDelayLoop {
 public:
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat64 = Eigen::Matrix<double, 6, 4>;
  using Mat46 = Eigen::Matrix<double, 4, 6>;
  using Vec4 = Eigen::Vector4d;

  SampledDelayLoop(const Mat6& A, const Mat64& B, const Mat46& G, double h)
      : A_(A), B_(B), G_(G), h_(h) {}

  // dx_k for k = 0 .. steps (dx_0 = x0 - x_f).
  std::vector<Vec6> trajectory(const Vec6& dx0, double tau, DelayPlace place, int steps) const {
    const int D = static_cast<int>(std::floor(tau / h_ + 1e-12));
    const double f = tau - D * h_;
    const Mat6 Phi = expm_state(h_), Phi_hf = expm_state(h_ - f);
    const Mat64 Gam_h = gamma(h_), Gam_f = gamma(f), Gam_hf = gamma(h_ - f);
    std::vector<Vec6> x{dx0};
    std::vector<Vec4> u;
    std::vector<Vec6> z{dx0};  // z_m = x(t_m - f); z_0 = x(0)
    for (int k = 0; k < steps; ++k) {
      Vec6 meas = dx0;
      if (place == DelayPlace::sensor && k - D >= 0) meas = f > 0 ? z[k - D] : x[k - D];
      if (place == DelayPlace::actuator) meas = x[k];
      u.push_back(-G_ * meas);
      const Vec6& xk = x[k];
      Vec6 next;
      if (place == DelayPlace::actuator) {
        const Vec4& now = u[std::max(0, k - D)];
        const Vec4& before = u[std::max(0, k - D - 1)];
        next = Phi * xk + Phi_hf * Gam_f * before + Gam_hf * now;
      } else {
        next = Phi * xk + Gam_h * u[k];
        z.push_back(Phi_hf * xk + Gam_hf * u[k]);
      }
      x.push_back(next);
    }
    return x;
  }

 private:
  Eigen::Matrix<double, 10, 10> expm_aug(double t) const {
    Eigen::Matrix<double, 10, 10> M = Eigen::Matrix<double, 10, 10>::Zero();
    M.topLeftCorner<6, 6>() = A_ * t;
    M.topRightCorner<6, 4>() = B_ * t;
    return M.exp();
  }
  Mat6 expm_state(double t) const { return expm_aug(t).topLeftCorner<6, 6>(); }
  Mat64 gamma(double t) const { return expm_aug(t).topRightCorner<6, 4>(); }

  Mat6 A_;
  Mat64 B_;
  Mat46 G_;
  double h_;
};

}  // namespace cosim::testing
