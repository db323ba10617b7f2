#include "polar_reduced_model.hpp"

#include <cmath>
#include <numbers>

namespace cosim {

PolarReducedState polar_reduced_derivatives(const PolarReducedState& q, const PolarControl& w,
                                            double k) {
  return {-q.r * std::cos(q.psi),                                       // (106)
          w.w1,                                                         // (105)
          w.w2 / q.r + (q.r / q.p) * std::sin(q.psi) + k * q.r * q.r};  // (107)
}

double velocity_angle(const ReducedRectState& z) {
  const double p = std::hypot(z.z1, z.z3);
  const double r = std::hypot(z.z2, z.z4);
  if (r == 0.0) return p > 0.0 ? std::atan2(z.z3, z.z1) + std::numbers::pi : 0.0;
  return std::atan2(z.z4, z.z2);
}

PolarReducedState to_polar(const ReducedRectState& z) {
  PolarReducedState q;
  q.p = std::hypot(z.z1, z.z3);
  q.r = std::hypot(z.z2, z.z4);
  const double theta = velocity_angle(z);
  const double phi = q.p > 0.0 ? std::atan2(z.z3, z.z1) : theta - std::numbers::pi;
  q.psi = wrap_angle(theta - phi - std::numbers::pi);
  return q;
}

ReducedRectState from_polar(const PolarReducedState& q, double phi) {
  const double theta = q.psi + phi + std::numbers::pi;
  return {q.p * std::cos(phi), q.r * std::cos(theta), q.p * std::sin(phi), q.r * std::sin(theta)};
}

ReducedRectState PolarReducedModel::derivatives(const ReducedRectState& z,
                                                const GimbalFrameControl& v) const {
  const double r2 = z.z2 * z.z2 + z.z4 * z.z4;
  return {z.z2, -k_ * r2 * z.z4 - v.v1, z.z4, k_ * r2 * z.z2 - v.v2};
}

ReducedRectState PolarReducedModel::step(const ReducedRectState& z, const GimbalFrameControl& v,
                                         double h, int n_sub) const {
  auto axpy = [](const ReducedRectState& a, const ReducedRectState& d, double c) {
    return ReducedRectState{a.z1 + c * d.z1, a.z2 + c * d.z2, a.z3 + c * d.z3, a.z4 + c * d.z4};
  };
  const double dt = h / n_sub;
  ReducedRectState x = z;
  for (int i = 0; i < n_sub; ++i) {
    const ReducedRectState k1 = derivatives(x, v);
    const ReducedRectState k2 = derivatives(axpy(x, k1, 0.5 * dt), v);
    const ReducedRectState k3 = derivatives(axpy(x, k2, 0.5 * dt), v);
    const ReducedRectState k4 = derivatives(axpy(x, k3, dt), v);
    x.z1 += dt / 6.0 * (k1.z1 + 2.0 * k2.z1 + 2.0 * k3.z1 + k4.z1);
    x.z2 += dt / 6.0 * (k1.z2 + 2.0 * k2.z2 + 2.0 * k3.z2 + k4.z2);
    x.z3 += dt / 6.0 * (k1.z3 + 2.0 * k2.z3 + 2.0 * k3.z3 + k4.z3);
    x.z4 += dt / 6.0 * (k1.z4 + 2.0 * k2.z4 + 2.0 * k3.z4 + k4.z4);
  }
  return x;
}

}  // namespace cosim
