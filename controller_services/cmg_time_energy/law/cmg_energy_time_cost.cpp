#include "cmg_energy_time_cost.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace cosim {

namespace {

// integral over [0, dt] of |a + (b - a) t/dt| dt.
double integral_abs_linear(double a, double b, double dt) {
  if (a * b >= 0.0) return 0.5 * (std::abs(a) + std::abs(b)) * dt;
  // Sign change at t* = dt |a| / (|a| + |b|): two triangles.
  return 0.5 * (a * a + b * b) / (std::abs(a) + std::abs(b)) * dt;
}

}  // namespace

double cmg_eq25_integrand(const CmgState& x, const CmgCommand& u, double k,
                          const CmgCostParameters& p) {
  return 2.0 * std::abs(p.h * u.u1 * u.u2) + std::abs(p.i_gimbals * x.theta3_dot * u.u3) + k;
}

double cmg_eq25_cost(std::span<const CmgTrajectorySample> samples, double k,
                     const CmgCostParameters& p) {
  double j = 0.0;
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    const CmgTrajectorySample& a = samples[i];
    const CmgTrajectorySample& b = samples[i + 1];
    const double dt = b.t - a.t;
    if (!(dt > 0.0)) throw std::invalid_argument("cmg_eq25_cost: times must strictly increase");
    j += (2.0 * std::abs(p.h * a.u.u1 * a.u.u2) + k) * dt;
    j += p.i_gimbals * std::abs(a.u.u3) * integral_abs_linear(a.x.theta3_dot, b.x.theta3_dot, dt);
  }
  return j;
}

}  // namespace cosim
