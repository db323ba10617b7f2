#include "cmg_actuator_limits.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace cosim {

namespace {

// Clips v to [-limit, limit]; sets clipped when it changed v.
double clip(double v, double limit, bool& clipped) {
  const double c = std::clamp(v, -limit, limit);
  clipped = c != v;
  return c;
}

}  // namespace

CmgActuatorLimits::CmgActuatorLimits(CmgActuatorLimitValues limits) : limits_(limits) {
  if (!(limits_.max_theta1_dot > 0.0 && limits_.max_theta2_dot > 0.0 &&
        limits_.max_theta3_dot > 0.0 && limits_.max_theta3_ddot > 0.0)) {
    throw std::invalid_argument("CmgActuatorLimits: every limit must be > 0");
  }
}

CmgLimitedCommand CmgActuatorLimits::apply(const CmgState& x, const CmgCommand& u, double h) const {
  if (!(h >= 0.0)) {
    throw std::invalid_argument("CmgActuatorLimits::apply: step h must be >= 0, got " +
                                std::to_string(h));
  }
  CmgLimitedCommand r;
  r.applied.u1 = clip(u.u1, limits_.max_theta1_dot, r.saturation.u1);
  r.applied.u2 = clip(u.u2, limits_.max_theta2_dot, r.saturation.u2);
  double u3 = clip(u.u3, limits_.max_theta3_ddot, r.saturation.u3);
  if (h > 0.0) {
    // x10(t0 + h) = x10 + u3 h must stay within +-max_theta3_dot.
    const double beta = limits_.max_theta3_ddot;
    const double lo = std::max(-beta, (-limits_.max_theta3_dot - x.theta3_dot) / h);
    const double hi = std::min(beta, (limits_.max_theta3_dot - x.theta3_dot) / h);
    double limited = u3;
    if (lo <= hi) {
      limited = std::clamp(u3, lo, hi);
    } else {
      // Out of bounds by more than beta h: decelerate at full rate towards the bound.
      limited = x.theta3_dot > 0.0 ? -beta : beta;
    }
    r.saturation.theta3_dot = limited != u3;
    u3 = limited;
  }
  r.applied.u3 = u3;
  return r;
}

}  // namespace cosim
