#pragma once
// Time-optimal control of the double integrator p'' = w, |w| <= a: the idealisation behind the
// CMG law (eq. 28 with the coupling eps = 0 and W bounded by alpha_bar = alpha H / I_x,
// eq. 37), and hence the "theoretical optimum time" the report compares its suboptimal law
// against (Table II). Bang-bang with at most one switch on the curve p = -v |v| / (2a).
//
// Units: whatever p is in (rad for the CMG platform angles), v in p/s, a in p/s^2, times in s.

namespace cosim {

// Minimum time from (p, v) to the origin (0, 0):
//   t = (v + 2 sqrt(a p + v^2/2)) / a  if p + v|v|/(2a) > 0, mirrored if < 0, |v|/a if = 0
// (the report's t_f = (b + sqrt(2 (b^2 + 2 a delta))) / delta of section IV-C for v = b, p = a).
// Throws std::invalid_argument unless a > 0.
double double_integrator_min_time(double p, double v, double a);

// Position at time t along that time-optimal trajectory (0 once the origin is reached).
double double_integrator_optimal_position(double p, double v, double a, double t);

// First time the time-optimal trajectory to the origin enters |p| <= r (0 if it starts
// inside; the min time if r = 0). E.g. from (7.5e-4 rad, 0) with a = alpha_bar = 2.1817e-3
// rad/s^2 and r = 1e-5 rad: 2 sqrt(7.5e-4/a) - sqrt(2 r/a) = 1.1727 - 0.0957 = 1.077 s.
// Throws std::invalid_argument unless a > 0 and r >= 0.
double double_integrator_time_to_circle(double p, double v, double a, double r);

// Two independent axes (p1, v1) with bound a1 and (p3, v3) with bound a3, each on its own
// time-optimal trajectory: the first time sqrt(p1^2 + p3^2) <= r (the circle of Table II in the
// x1-x3 plane). Found by sampling the analytic trajectories (1e5 samples) and bisecting the
// first crossing to 1e-12 s. Throws std::invalid_argument unless a1, a3 > 0 and r >= 0.
double double_integrator_pair_time_to_circle(double p1, double v1, double a1, double p3, double v3,
                                             double a3, double r);

}  // namespace cosim
