#pragma once
// The full-order (6-state) tendon-arm model of section 2.2 and appendix B, eq. (2.48):
// x = (theta, phi, psi, theta_dot, phi_dot, psi_dot). Tendon wrapping geometry of eqs.
// (2.5)-(2.32) and, when a pair is completely unwrapped, of appendix A; torques of eqs.
// (2.35)-(2.38) / (A.3)-(A.11) with gravity (2.33)-(2.34); Euler's equations (2.39) with J1 = J2
// = J (2.40) and Omega of eq. (2.41); motor dynamics (2.42) with r gamma_i = l0 - l_i (2.43)
// differentiated exactly (2.44)-(2.45).
//
// Units: SI (rad, rad/s, rad/s^2, A, N, m). outputs.wrapping says which case was used.

#include "tendon_model.hpp"

namespace cosim {

class FullTendonModel final : public TendonModel {
 public:
  explicit FullTendonModel(TendonParameters p = {});

  std::size_t state_size() const noexcept override { return 6; }
  std::string_view name() const noexcept override { return "full"; }
  const TendonParameters& parameters() const noexcept override { return p_; }
  TendonEvaluation evaluate(const TendonState& x, const TendonCommand& u) const override;

 private:
  TendonParameters p_;
  std::array<double, 4> l0_;  // eq. (2.43), l_i(0, 0, 0)
};

}  // namespace cosim
