#pragma once
// The reduced-order (4-state) tendon-arm model of section 2.3: rho = 0 (eq. 2.49), so the
// tendons do not wrap and psi drops out; x = (theta, phi, theta_dot, phi_dot), eq. (2.60),
// with theta_ddot, phi_ddot from eq. (2.59) (N of eq. 2.58, L-terms of eq. 2.57) and the
// tensions from eq. (2.53).
//
// Units: SI (rad, rad/s, rad/s^2, A, N, m). psi_dot and psi_ddot are returned as 0.

#include "tendon_model.hpp"

namespace cosim {

class ReducedTendonModel final : public TendonModel {
 public:
  explicit ReducedTendonModel(TendonParameters p = {});

  std::size_t state_size() const noexcept override { return 4; }
  std::string_view name() const noexcept override { return "reduced"; }
  const TendonParameters& parameters() const noexcept override { return p_; }
  TendonEvaluation evaluate(const TendonState& x, const TendonCommand& u) const override;

 private:
  TendonParameters p_;
  std::array<double, 4> l0_;  // eq. (2.43), l_i(0, 0)
};

}  // namespace cosim
