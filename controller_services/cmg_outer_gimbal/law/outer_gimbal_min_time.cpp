#include "outer_gimbal_min_time.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cosim {

double outer_gimbal_delta(double i_gimbals, double beta, double iz) {
  if (!(i_gimbals > 0.0) || !(beta > 0.0) || !(iz > 0.0)) {
    throw std::invalid_argument("outer_gimbal_delta: I, beta and I_z must all be > 0");
  }
  return i_gimbals * beta / iz;
}

double outer_gimbal_min_time(double a, double b, double delta) {
  if (!(delta > 0.0)) throw std::invalid_argument("outer_gimbal_min_time: delta must be > 0");
  const double s = a + b * std::abs(b) / (2.0 * delta);  // the switching function
  // max(0, .) only guards rounding: b^2 + 2 a delta = 2 delta s + b^2 - b|b| >= 0 for s > 0.
  if (s > 0.0) return (b + std::sqrt(std::max(0.0, 2.0 * (b * b + 2.0 * a * delta)))) / delta;
  if (s < 0.0) return (-b + std::sqrt(std::max(0.0, 2.0 * (b * b - 2.0 * a * delta)))) / delta;
  return std::abs(b) / delta;
}

}  // namespace cosim
