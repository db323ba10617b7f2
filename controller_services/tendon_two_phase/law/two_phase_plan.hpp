#pragma once
// What the two-phase controller of AI Memo 617 chapter 6 needs for one set-point command
// (section 6.4, "When a set-point command is issued..."): the open-loop control of phase 1 (a
// piecewise-constant profile on the planner's 5 ms grid, applied from the upright rest start)
// and the regulator of phase 2, u = u_f - G dx (eq. 6.3), with the steady-state control u_f of
// the exact target (section 5.4) and a gain G.
//
// Two sources (TwoPhasePlanSource):
//   online  (ours)    plan_time_optimal() (chapters 3-4) and design_tendon_lqr() (chapter 5)
//                     for the exact target, when the command arrives;
//   table   (memo's)  the open-loop control and the gain of the centre of the target's region,
//                     from precomputed tables (sections 6.2, 6.3), u_f for the exact target.
//
// Units: rad, rad/s, A, s.

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "tendon_setpoint.hpp"
#include "tendon_types.hpp"

namespace cosim {

struct OpenLoopProfile {
  double dt = 0.005;                 // s, one cell (the memo's 5 ms sampling, section 6.2)
  std::vector<TendonCommand> cells;  // cell k holds on [k dt, (k+1) dt); t_f = size() * dt
  double t_f() const { return dt * static_cast<double>(cells.size()); }
};

struct TwoPhasePlan {
  TendonJointSetpoint target;          // the commanded set-point (x_f of eq. 6.3), rad
  TendonJointSetpoint profile_target;  // what the open-loop control was computed for (the
                                       // region's centre in table mode; = target online)
  OpenLoopProfile profile;             // phase 1
  TendonCommand u_f;                   // A, steady state at `target` (section 5.4)
  Eigen::Matrix<double, 4, 6> G = Eigen::Matrix<double, 4, 6>::Zero();  // eq. (6.3)
  double planning_s = 0.0;  // wall-clock time spent making this plan (measured, not simulated)
  std::string source;       // one line: how the plan was made (for the run's events)
};

class TwoPhasePlanSource {
 public:
  virtual ~TwoPhasePlanSource() = default;
  // "online" | "table": also the mode byte of the supervisor's state blob.
  virtual const char* mode() const noexcept = 0;
  // The plan for a move from upright rest to `target`. Throws std::invalid_argument (with a
  // message naming the problem and the values) when the target cannot be reached.
  virtual TwoPhasePlan plan(const TendonJointSetpoint& target) const = 0;
};

// The working space of eq. (6.1): 0 <= alpha <= pi/4, -pi/4 <= psi <= pi/4 (any beta). Throws
// std::invalid_argument naming the violated bound, with the target in degrees, otherwise.
void require_in_working_space(const TendonJointSetpoint& target);

}  // namespace cosim
