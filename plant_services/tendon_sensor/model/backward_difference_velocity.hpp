#pragma once
// Velocities from angle measurements by backward differences, AI Memo 617 section 7.2, item 1b:
// "For the tendon arm, we have only angle measurements but not velocity measurements ... the
// simplest way, of course, is to use backward differencing of the angles to approximate the
// velocity terms":
//
//   theta_dot_k ~ (theta_k - theta_{k-1}) / h,  and the same for phi and psi,
//
// with h the sampling period (the co-simulation step; the memo's 5 ms). The angles pass
// unchanged; the true velocities of the input are discarded. Before a second sample exists
// (k = 0) there is no difference: the estimate is `initial_velocity` (0 by default, the arm
// starting at rest as in section 6.1). The estimate lags the true velocity by about h / 2 and is
// exact for a constant velocity.
//
// Units: rad, rad/s, s.

#include <stdexcept>

#include "tendon_types.hpp"

namespace cosim {

class BackwardDifferenceVelocity {
 public:
  explicit BackwardDifferenceVelocity(TendonState initial_velocity = {})
      : initial_(initial_velocity) {}

  // The measurement for a sample of angles taken h seconds after the previous one (h > 0; the
  // h of the first sample is not used). Only x's angles are read.
  TendonState push(const TendonState& x, double h) {
    if (!(h > 0.0)) throw std::invalid_argument("backward difference: the step must be > 0 s");
    TendonState out{x.theta, x.phi, x.psi, initial_.theta_dot, initial_.phi_dot, initial_.psi_dot};
    if (has_previous_) {
      out.theta_dot = (x.theta - previous_.theta) / h;
      out.phi_dot = (x.phi - previous_.phi) / h;
      out.psi_dot = (x.psi - previous_.psi) / h;
    }
    previous_ = x;
    has_previous_ = true;
    return out;
  }

 private:
  TendonState initial_;
  TendonState previous_{};
  bool has_previous_ = false;
};

}  // namespace cosim
