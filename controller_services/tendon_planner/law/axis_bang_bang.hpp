#pragma once
// The one-axis bang-bang estimate of T_min (section 4.3, "Choice of t_f"): move theta alone
// from 0 to theta_f with u_3 = u_4 = 0 (phi then stays 0), or phi alone to phi_f with
// u_1 = u_2 = 0, by one tendon of the pair at u_max until the switch time and the antagonist at
// u_max after it; search the switch time (one-dimensional) so that the axis stops (rate zero)
// exactly at the target. The larger of the two stop times estimates T_min.
//
// Which tendon accelerates the axis toward the target is read off the sign of B at x = 0
// (eq. 3.18): with c1 = -Kr I1/l1 + Kr I2/l2 and c2 = -Kr I3/l3 + Kr I4/l4 of eq. (2.59), I2
// and I4 drive theta and phi positive (as Table 2-1 shows for I2 = I4 = 4 A).
//
// Units: SI (rad, s, A).

#include "planner_dynamics.hpp"
#include "planner_types.hpp"

namespace cosim {

struct AxisBangBang {
  TendonPair pair = TendonPair::k12;  // 12 for theta, 34 for phi
  int accelerating = 0;               // tendon index 0..3 on [0, t_switch)
  int decelerating = 0;               // its antagonist on [t_switch, t_final]
  double t_switch = 0.0;              // s
  double t_final = 0.0;               // s, rate back to zero at the target
  int steps = 0;                      // ceil(t_final / dt)
};

// axis 0 = theta, 1 = phi; target in rad (either sign, |target| < pi/2). `h` is the RK4 step
// of the (continuous-switch) simulation; the stop time is interpolated between steps.
// `switch_tolerance` (s) ends the bisection on the switch time.
// `start` (ours, for planning from where the arm is, issue 18): the move begins at that state
// instead of upright rest, the other axis held at its angle there; `target` stays absolute and
// the tendon that accelerates is read off B at `start`. The default, rest at 0, is the memo's.
AxisBangBang axis_bang_bang(const PlannerDynamics& dyn, int axis, double target, double u_max,
                            double dt, double h = 1e-4, double switch_tolerance = 1e-10,
                            const PlanVec& start = PlanVec{});

}  // namespace cosim
