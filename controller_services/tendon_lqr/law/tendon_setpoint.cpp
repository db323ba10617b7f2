#include "tendon_setpoint.hpp"

#include <cmath>
#include <numbers>

namespace cosim {

TendonJointSetpoint to_joint(const TendonPolarSetpoint& s) {
  // Arm axis (cos th sin ph, -sin th, cos th cos ph) = (sin a cos b, -sin a sin b, cos a).
  const double sa = std::sin(s.alpha);
  return {std::asin(sa * std::sin(s.beta)), std::atan2(sa * std::cos(s.beta), std::cos(s.alpha)),
          s.psi};
}

TendonPolarSetpoint to_polar(const TendonJointSetpoint& s) {
  const double x = std::cos(s.theta) * std::sin(s.phi);  // sin a cos b
  const double y = std::sin(s.theta);                    // sin a sin b
  const double z = std::cos(s.theta) * std::cos(s.phi);  // cos a
  const double alpha = std::atan2(std::hypot(x, y), z);
  double beta = (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x);
  if (beta < 0.0) beta += 2.0 * std::numbers::pi;
  return {alpha, beta, s.psi};
}

}  // namespace cosim
