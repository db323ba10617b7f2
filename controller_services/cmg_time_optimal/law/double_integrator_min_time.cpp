#include "double_integrator_min_time.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cosim {

namespace {

double sgn(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }

void require_positive(double a) {
  if (!(a > 0.0)) throw std::invalid_argument("double integrator: the bound a must be > 0");
}

void require_radius(double r) {
  if (!(r >= 0.0)) throw std::invalid_argument("double integrator: the radius r must be >= 0");
}

// The two bang-bang arcs: w = w1 for t1, then w = w2 = -w1 for t2, switching at (ps, vs).
struct Arcs {
  double w1 = 0.0, t1 = 0.0;
  double ps = 0.0, vs = 0.0;
  double w2 = 0.0, t2 = 0.0;
};

Arcs optimal_arcs(double p, double v, double a) {
  Arcs arcs;
  const double s = p + v * std::abs(v) / (2.0 * a);  // switching function
  const double sigma = sgn(s);
  if (sigma == 0.0) {  // already on the switching curve (or at the origin): one arc
    arcs.ps = p;
    arcs.vs = v;
    arcs.w2 = -a * sgn(v);
    arcs.t2 = std::abs(v) / a;
    return arcs;
  }
  arcs.w1 = -a * sigma;
  arcs.vs = -sigma * std::sqrt(std::max(0.0, sigma * a * p + 0.5 * v * v));
  arcs.t1 = sigma * (v - arcs.vs) / a;
  arcs.ps = p + v * arcs.t1 + 0.5 * arcs.w1 * arcs.t1 * arcs.t1;
  arcs.w2 = -arcs.w1;
  arcs.t2 = std::abs(arcs.vs) / a;
  return arcs;
}

// Smallest root in [0, t_max] of c0 + c1 tau + c2 tau^2, or a negative value if none.
double first_root(double c0, double c1, double c2, double t_max) {
  const double slack = 1e-12 * std::max(1.0, t_max);
  auto in_range = [&](double tau) { return tau >= -slack && tau <= t_max + slack; };
  double best = -1.0;
  auto consider = [&](double tau) {
    if (in_range(tau)) {
      tau = std::clamp(tau, 0.0, t_max);
      if (best < 0.0 || tau < best) best = tau;
    }
  };
  if (c2 == 0.0) {
    if (c1 != 0.0) consider(-c0 / c1);
    return best;
  }
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  if (disc < 0.0) return best;
  // Numerically stable pair of roots.
  const double q = -0.5 * (c1 + (c1 >= 0.0 ? 1.0 : -1.0) * std::sqrt(disc));
  if (q != 0.0) {
    consider(q / c2);
    consider(c0 / q);
  } else {
    consider(0.0);
  }
  return best;
}

}  // namespace

double double_integrator_min_time(double p, double v, double a) {
  require_positive(a);
  const Arcs arcs = optimal_arcs(p, v, a);
  return arcs.t1 + arcs.t2;
}

double double_integrator_optimal_position(double p, double v, double a, double t) {
  require_positive(a);
  const Arcs arcs = optimal_arcs(p, v, a);
  if (t <= 0.0) return p;
  if (t <= arcs.t1) return p + v * t + 0.5 * arcs.w1 * t * t;
  const double tau = t - arcs.t1;
  if (tau >= arcs.t2) return 0.0;  // arrived (exactly, not up to rounding)
  return arcs.ps + arcs.vs * tau + 0.5 * arcs.w2 * tau * tau;
}

double double_integrator_time_to_circle(double p, double v, double a, double r) {
  require_positive(a);
  require_radius(r);
  if (std::abs(p) <= r) return 0.0;
  const Arcs arcs = optimal_arcs(p, v, a);
  if (r == 0.0) return arcs.t1 + arcs.t2;
  // Coming from outside, the first entry is the first crossing of the near edge.
  const double edge = p > r ? r : -r;
  const double tau1 = first_root(p - edge, v, 0.5 * arcs.w1, arcs.t1);
  if (tau1 >= 0.0) return tau1;
  const double tau2 = first_root(arcs.ps - edge, arcs.vs, 0.5 * arcs.w2, arcs.t2);
  return arcs.t1 + (tau2 >= 0.0 ? tau2 : arcs.t2);
}

double double_integrator_pair_time_to_circle(double p1, double v1, double a1, double p3, double v3,
                                             double a3, double r) {
  require_positive(a1);
  require_positive(a3);
  require_radius(r);
  auto inside = [&](double t) {
    const double q1 = double_integrator_optimal_position(p1, v1, a1, t);
    const double q3 = double_integrator_optimal_position(p3, v3, a3, t);
    return std::hypot(q1, q3) <= r;
  };
  if (inside(0.0)) return 0.0;
  const double t_end =
      std::max(double_integrator_min_time(p1, v1, a1), double_integrator_min_time(p3, v3, a3));
  constexpr int kSamples = 100000;
  double lo = 0.0;
  double hi = t_end;
  for (int k = 1; k <= kSamples; ++k) {
    const double t = t_end * static_cast<double>(k) / kSamples;
    if (inside(t)) {
      hi = t;
      break;
    }
    lo = t;
  }
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace cosim
