#pragma once
// The regulator of AI Memo 617 eq. (6.3), u = u_f - G dx with dx = x - x_f, clamped to the
// control constraint of eq. (5.13), 0 <= u_i <= u_max (the memo's PMI motors: 4.4 A). The LQR
// design itself ignores (5.13); clamping is what the hardware does, so each call reports which
// components were clamped.
//
// Units: x in rad, rad/s; u in A.

#include <Eigen/Dense>
#include <array>

#include "tendon_types.hpp"

namespace cosim {

enum class TendonSaturation { kNone, kLow, kHigh };  // kLow: clamped to 0, kHigh: to u_max

struct TendonFeedbackOutput {
  TendonCommand u;                              // A, clamped
  TendonCommand u_unclamped;                    // A, u_f - G dx
  std::array<TendonSaturation, 4> saturated{};  // per component
  bool any_saturated() const noexcept;
};

class TendonLqrFeedback {
 public:
  // Throws std::invalid_argument when u_max <= 0.
  TendonLqrFeedback(TendonState x_f, TendonCommand u_f, Eigen::Matrix<double, 4, 6> G,
                    double u_max = 4.4);
  TendonFeedbackOutput operator()(const TendonState& x) const;

  const TendonState& setpoint() const noexcept { return x_f_; }
  const TendonCommand& steady_state() const noexcept { return u_f_; }
  const Eigen::Matrix<double, 4, 6>& gain() const noexcept { return G_; }
  double u_max() const noexcept { return u_max_; }

 private:
  TendonState x_f_;
  TendonCommand u_f_;
  Eigen::Matrix<double, 4, 6> G_;
  double u_max_;
};

}  // namespace cosim
