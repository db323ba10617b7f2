#pragma once
// Table mode of the two-phase controller: the memo's scheme (AI Memo 617 sections 6.1-6.4). The
// working space (eq. 6.1) is partitioned into coarse regions; a target gets its region centre's
// open-loop control from the trajectory table (section 6.2: straight-line form of figure 6-3,
// first quadrant stored, the other quadrants by exchanging u1/u2 and u3/u4) and the gain G of
// its region from the gain table (section 6.3: main components of the upright design, cross
// components per region, quadrants 3/4 by the row-exchange / sign rule); u_f is computed for
// the exact target (section 6.4: "At the same time, the steady-state current at the final
// position is calculated").
//
// The tables are files made by `tendon_design` (or built here on the fly by
// TablePlanSource::build()); both must use the same partition.
//
// Units: rad, A, s.

#include <memory>

#include "gain_table.hpp"
#include "trajectory_table.hpp"
#include "two_phase_plan.hpp"

namespace cosim {

class TablePlanSource final : public TwoPhasePlanSource {
 public:
  // Throws std::invalid_argument when the two tables use different partitions.
  TablePlanSource(TrajectoryTable trajectories, GainTable gains, TendonParameters parameters = {});
  // Plans and designs the tables for `partition` now (every first-quadrant centre is planned:
  // a few seconds).
  static TablePlanSource build(const WorkspacePartition& partition, const PlannerOptions& planner,
                               const GainTableOptions& gains);

  const char* mode() const noexcept override { return "table"; }
  // Throws std::invalid_argument: target outside eq. (6.1) or the partition, or no feasible
  // steady state at the target.
  TwoPhasePlan plan(const TendonJointSetpoint& target) const override;
  // A planner process asking from the arm's state x0 (issue 18): the tables hold moves from
  // upright rest only (section 6.1, "the manipulator starts from the upright position at
  // rest"), so x0 must be at rest there (every angle within kRestTolerance rad, every rate
  // within kRestTolerance rad/s) and the plan is plan(target). Throws std::invalid_argument
  // naming the state otherwise.
  TwoPhasePlan plan_from(const TendonState& x0, const TendonJointSetpoint& target) const;
  // 1e-3 rad (and rad/s): ours. Well inside what the regulator of phase 2 makes up at the end
  // of the move (the 0.01 rad of the settle checks), and far below any move's start.
  static constexpr double kRestTolerance = 1e-3;

  const TrajectoryTable& trajectories() const noexcept { return trajectories_; }
  const GainTable& gains() const noexcept { return gains_; }

 private:
  TrajectoryTable trajectories_;
  GainTable gains_;
  TendonParameters parameters_;
};

}  // namespace cosim
