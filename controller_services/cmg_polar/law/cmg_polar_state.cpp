#include "cmg_polar_state.hpp"

#include <cmath>
#include <numbers>

namespace cosim {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

double wrap_angle(double a) noexcept {
  a = std::remainder(a, 2.0 * kPi);  // [-pi, pi]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

double CmgPolarState::theta() const noexcept { return wrap_angle(psi + phi + kPi); }
double CmgPolarState::sigma() const noexcept { return wrap_angle(eta + theta() + kPi); }

CmgPolarState to_polar(const CmgState& x, const CmgPolarScaling& c) {
  const double c9 = std::cos(x.theta3);
  const double s9 = std::sin(x.theta3);
  // eqs. (45)-(50), with the I_x/H, I_y/H, I_z/H reading (see the header).
  const double y1 = c.ix / c.h * x.theta_x;
  const double y2 = c.ix / c.h * x.theta_x_dot;
  const double y3 = c.iy / c.h * x.theta_y;
  const double y4 = c.iy / c.h * x.theta_y_dot;
  const double y7 = x.theta1 * s9 + x.theta2 * c9;
  const double y8 = -x.theta1 * c9 + x.theta2 * s9;

  CmgPolarState q;
  q.p = std::hypot(y1, y3);
  q.r = std::hypot(y2, y4);
  q.s = std::hypot(y7, y8);
  double theta = std::atan2(y4, y2);
  if (q.p > 0.0) {
    q.phi = std::atan2(y3, y1);
    if (q.r == 0.0) theta = q.phi + kPi;  // psi = 0 at rest (header)
  } else {
    q.phi = theta - kPi;  // psi = 0 at p = 0
  }
  q.psi = wrap_angle(theta - q.phi - kPi);                            // eq. (78)
  const double sigma = q.s > 0.0 ? std::atan2(y8, y7) : theta + kPi;  // eta = 0 if s = 0
  q.eta = wrap_angle(sigma - theta - kPi);                            // eq. (86)
  q.y5 = c.iz / c.h * x.theta_z;
  q.y6 = c.iz / c.h * x.theta_z_dot;
  q.y9 = x.theta3;
  q.y10 = x.theta3_dot;
  return q;
}

CmgState from_polar(const CmgPolarState& q, const CmgPolarScaling& c) {
  const double theta = q.theta();
  const double sigma = q.sigma();
  const double y1 = q.p * std::cos(q.phi);
  const double y3 = q.p * std::sin(q.phi);
  const double y2 = q.r * std::cos(theta);
  const double y4 = q.r * std::sin(theta);
  const double y7 = q.s * std::cos(sigma);
  const double y8 = q.s * std::sin(sigma);
  const double c9 = std::cos(q.y9);
  const double s9 = std::sin(q.y9);
  CmgState x;
  x.theta_x = c.h / c.ix * y1;
  x.theta_x_dot = c.h / c.ix * y2;
  x.theta_y = c.h / c.iy * y3;
  x.theta_y_dot = c.h / c.iy * y4;
  x.theta_z = c.h / c.iz * q.y5;
  x.theta_z_dot = c.h / c.iz * q.y6;
  // Inverse of the rotation (48), (49): x7 = y7 sin x9 - y8 cos x9, x8 = y7 cos x9 + y8 sin x9.
  x.theta1 = y7 * s9 - y8 * c9;
  x.theta2 = y7 * c9 + y8 * s9;
  x.theta3 = q.y9;
  x.theta3_dot = q.y10;
  return x;
}

GimbalFrameControl v_from_u(double u1, double u2, double x9) noexcept {
  const double c9 = std::cos(x9);
  const double s9 = std::sin(x9);
  return {u1 * s9 + u2 * c9,    // eq. (51)
          -u1 * c9 + u2 * s9};  // eq. (52), sign of the u1 term corrected (header)
}

void u_from_v(const GimbalFrameControl& v, double x9, double& u1, double& u2) noexcept {
  const double c9 = std::cos(x9);
  const double s9 = std::sin(x9);
  u1 = v.v1 * s9 - v.v2 * c9;
  u2 = v.v1 * c9 + v.v2 * s9;
}

PolarControl w_from_v(const GimbalFrameControl& v, double theta) noexcept {
  const double ct = std::cos(theta);
  const double st = std::sin(theta);
  return {-v.v1 * ct - v.v2 * st,  // eq. (79)
          v.v1 * st - v.v2 * ct};  // eq. (80)
}

GimbalFrameControl v_from_w(const PolarControl& w, double theta) noexcept {
  const double ct = std::cos(theta);
  const double st = std::sin(theta);
  return {-w.w1 * ct + w.w2 * st,   // eq. (81)
          -w.w1 * st - w.w2 * ct};  // eq. (82)
}

}  // namespace cosim
