#pragma once
// Actuator saturation of the CMG, NASA CR-66904 section IV-D: "the limits of the gimbal rates
// are expressed as |theta1_dot| <= 5 deg/s, |theta2_dot| <= 5 deg/s, |theta3_dot| <= 20 deg/s",
// and the outer gimbal acceleration bound |theta3_ddot| <= beta = 0.1745 rad/s^2 (section IV-C).
// Pure: no state, the same inputs give the same applied command.
//
// Units are the report's: rad/s, rad/s^2, s.

#include <numbers>

#include "cosim/types/cmg_types.hpp"

namespace cosim {

struct CmgActuatorLimitValues {
  double max_theta1_dot = 5.0 * std::numbers::pi / 180.0;   // |u1|, rad/s (alpha = pi/36)
  double max_theta2_dot = 5.0 * std::numbers::pi / 180.0;   // |u2|, rad/s
  double max_theta3_dot = 20.0 * std::numbers::pi / 180.0;  // |x10|, rad/s
  double max_theta3_ddot = 0.1745;                          // |u3|, rad/s^2 (beta)
};

// Which limits changed the command. u3: |u3| > beta was clipped to beta; theta3_dot: u3 was
// (further) reduced so that the outer gimbal rate stays within its bound over the step.
struct CmgSaturation {
  bool u1 = false;
  bool u2 = false;
  bool u3 = false;
  bool theta3_dot = false;
  bool any() const noexcept { return u1 || u2 || u3 || theta3_dot; }
  bool operator==(const CmgSaturation&) const = default;
};

struct CmgLimitedCommand {
  CmgCommand applied;
  CmgSaturation saturation;
};

class CmgActuatorLimits {
 public:
  // Throws std::invalid_argument unless every limit is > 0.
  explicit CmgActuatorLimits(CmgActuatorLimitValues limits = {});

  // The command actually applied over a held step of length h >= 0 from state x:
  //   u1, u2 clipped to +-max_theta1_dot, +-max_theta2_dot;
  //   u3 clipped to +-max_theta3_ddot, then (h > 0) to the range keeping
  //   |x10 + u3 h| <= max_theta3_dot at the step end (x10 is linear in t over the held step, so
  //   the bound then holds all through the step when it holds at its start). If x10 is already
  //   out of bounds by more than one step at full acceleration can correct, u3 = -beta sgn x10.
  // Throws std::invalid_argument for h < 0.
  CmgLimitedCommand apply(const CmgState& x, const CmgCommand& u, double h) const;

  const CmgActuatorLimitValues& limits() const noexcept { return limits_; }

 private:
  CmgActuatorLimitValues limits_;
};

}  // namespace cosim
