#include "axis_bang_bang.hpp"

#include <cmath>
#include <stdexcept>

namespace cosim {
namespace {

PlanVec rk4(const PlannerDynamics& dyn, const PlanVec& x, const PlanVec& u, double h) {
  auto add = [](const PlanVec& a, double c, const PlanVec& b) {
    return PlanVec{a[0] + c * b[0], a[1] + c * b[1], a[2] + c * b[2], a[3] + c * b[3]};
  };
  const PlanVec k1 = dyn.f(x, u);
  const PlanVec k2 = dyn.f(add(x, 0.5 * h, k1), u);
  const PlanVec k3 = dyn.f(add(x, 0.5 * h, k2), u);
  const PlanVec k4 = dyn.f(add(x, h, k3), u);
  PlanVec out{};
  for (std::size_t i = 0; i < 4; ++i)
    out[i] = x[i] + h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return out;
}

struct Stop {
  double t = 0.0;      // s, when the axis rate returns to zero
  double angle = 0.0;  // rad, the axis angle then (signed toward the target: +)
};

// Accelerate until t_switch, then decelerate until the rate changes sign.
Stop run(const PlannerDynamics& dyn, const PlanVec& start, int axis, double sign, int acc, int dec,
         double u_max, double t_switch, double h) {
  PlanVec x = start;
  double t = 0.0;
  const std::size_t ia = static_cast<std::size_t>(axis), ir = ia + 2;
  // The switch falls exactly on a step boundary: a short first step lands on it.
  const int n_acc = static_cast<int>(std::ceil(t_switch / h));
  const double h_acc = n_acc > 0 ? t_switch / n_acc : 0.0;
  PlanVec u{};
  u[static_cast<std::size_t>(acc)] = u_max;
  for (int k = 0; k < n_acc; ++k) x = rk4(dyn, x, u, h_acc), t += h_acc;
  u = {};
  u[static_cast<std::size_t>(dec)] = u_max;
  for (int k = 0; k < 200000; ++k) {
    const PlanVec xn = rk4(dyn, x, u, h);
    // Past pi/2 (singular N, note after eq. 2.62) the axis has certainly overshot any target
    // inside the domain: report an infinite stop angle so the bisection moves down.
    if (!std::isfinite(xn[ir])) return {t, INFINITY};
    if (sign * xn[ir] <= 0.0) {
      // Linear interpolation of the rate's zero crossing inside the step.
      const double f = x[ir] / (x[ir] - xn[ir]);
      return {t + f * h, sign * (x[ia] + f * (xn[ia] - x[ia]) - start[ia])};
    }
    x = xn, t += h;
  }
  throw std::runtime_error("axis_bang_bang: the axis does not stop");
}

}  // namespace

AxisBangBang axis_bang_bang(const PlannerDynamics& dyn, int axis, double target, double u_max,
                            double dt, double h, double switch_tolerance, const PlanVec& start) {
  AxisBangBang r;
  r.pair = axis == 0 ? TendonPair::k12 : TendonPair::k34;
  const int first = axis == 0 ? 0 : 2;
  const PlanMat b = dyn.dfdu(start);
  const std::size_t row = static_cast<std::size_t>(axis + 2);
  // The tendon whose current accelerates the axis toward the target (header comment).
  const double travel = target - start[static_cast<std::size_t>(axis)];
  const double sign = travel >= 0.0 ? 1.0 : -1.0;
  const bool second_drives = sign * b[row][static_cast<std::size_t>(first + 1)] > 0.0;
  r.accelerating = second_drives ? first + 1 : first;
  r.decelerating = second_drives ? first : first + 1;
  const double goal = std::abs(travel);
  if (goal == 0.0) return r;
  // Bracket the switch time, then bisect: the stop angle increases with the switch time.
  double lo = 0.0, hi = 0.02;
  while (run(dyn, start, axis, sign, r.accelerating, r.decelerating, u_max, hi, h).angle < goal) {
    lo = hi;
    hi += 0.02;
    if (hi > 10.0) throw std::runtime_error("axis_bang_bang: target not reachable");
  }
  for (int k = 0; k < 60 && hi - lo > switch_tolerance; ++k) {
    const double mid = 0.5 * (lo + hi);
    (run(dyn, start, axis, sign, r.accelerating, r.decelerating, u_max, mid, h).angle < goal ? lo
                                                                                             : hi) =
        mid;
  }
  r.t_switch = 0.5 * (lo + hi);
  r.t_final = run(dyn, start, axis, sign, r.accelerating, r.decelerating, u_max, r.t_switch, h).t;
  r.steps = static_cast<int>(std::ceil(r.t_final / dt - 1e-9));
  return r;
}

}  // namespace cosim
