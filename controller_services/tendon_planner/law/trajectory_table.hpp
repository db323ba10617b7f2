#pragma once
// The trajectory table of AI Memo 617 section 6.2: the working space (eq. 6.1) is partitioned
// into regions (workspace_partition.hpp), the time-optimal open-loop control of each region's
// center is planned (chapter 4, time_optimal_planner.hpp) and stored in the straight-line form
// of figure 6-3 (straight_line_profile.hpp), and every target in a region is given its center's
// control (section 6.1: "use the same value throughout a region").
//
// Symmetry (section 6.2): only the regions whose centers have theta >= 0 and phi >= 0 (the
// first quadrant, 0 <= beta <= pi/2 with its edges) are planned; a region of another quadrant
// takes the profile of its first-quadrant mirror with u1 <-> u2 exchanged when its center has
// theta < 0 and u3 <-> u4 exchanged when phi < 0 (mirror_profile()).
//
// File format (JSON, save()/load()): {"format": "cosim.tendon.trajectory_table", "version": 1,
// "partition": "15:1,45:8", "dt", "u_max", "entries": [{"region", "alpha", "beta", "theta_f",
// "phi_f", "steps", "t_f", "reached", "pair12": {"h1", "h2", "t1", "t2", "t3"}, "pair34": {...},
// "fit_rms", "fit_max_abs"}, ...]} with one entry per planned (first-quadrant) region.
//
// Units: SI (rad, A, s).
//
// CMake: link cosim_tendon_tables (this, straight_line_profile.hpp; it brings cosim_tendon_lqr
// with workspace_partition.hpp and gain_table.hpp).

#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "straight_line_profile.hpp"
#include "time_optimal_planner.hpp"
#include "workspace_partition.hpp"

namespace cosim {

// One planned region.
struct TrajectoryTableEntry {
  int region = 0;             // index in the partition (a first-quadrant region)
  TrajectoryProfile profile;  // theta_f, phi_f = the region's center
  bool reached = false;       // the plan met its terminal tolerance (PlanResult::reached)
  ProfileFitError fit;        // straight-line fit vs the plan's controls
};

// What lookup_detail() found.
struct TrajectoryLookup {
  TrajectoryProfile profile;  // the stored profile with the section 6.2 exchanges applied;
                              // its theta_f / phi_f are those of the target's region center
  int region = 0;             // the target's region
  int source_region = 0;      // the first-quadrant region whose plan was used
  bool exchanged_12 = false;  // u1 <-> u2 (the region's center has theta < 0)
  bool exchanged_34 = false;  // u3 <-> u4 (the region's center has phi < 0)
};

class TrajectoryTable {
 public:
  // Called after each region is planned: (done, total, entry).
  using Progress = std::function<void(int, int, const TrajectoryTableEntry&)>;

  TrajectoryTable() = default;
  // entries must be exactly the first-quadrant regions of the partition, each once
  // (std::invalid_argument otherwise).
  TrajectoryTable(WorkspacePartition partition, std::vector<TrajectoryTableEntry> entries);

  // Plans every first-quadrant region's center with plan_time_optimal(options), fits the
  // straight-line form and refines its levels toward the center's end state
  // (refine_profile_levels()); `fit` compares the stored profile with the plan's controls. The
  // upright center (alpha = 0) gets the zero profile (steps = 0: there is nothing to move; phase 2
  // starts at once).
  static TrajectoryTable build(const WorkspacePartition& partition,
                               const PlannerOptions& options = {}, const Progress& progress = {});

  // The first-quadrant regions of a partition (the ones build() plans), in index order.
  static std::vector<int> planned_regions(const WorkspacePartition& partition);

  nlohmann::json to_json() const;
  static TrajectoryTable from_json(const nlohmann::json& j);  // std::invalid_argument
  void save(const std::string& path) const;                   // std::runtime_error on I/O
  static TrajectoryTable load(const std::string& path);       // std::runtime_error / invalid_arg

  // The profile for a target (rad): its region's, with the symmetry applied. Throws
  // std::out_of_range for a target outside the partition (alpha > alpha_max()).
  TrajectoryProfile lookup(double theta_f, double phi_f) const;
  TrajectoryLookup lookup_detail(double theta_f, double phi_f) const;

  const WorkspacePartition& partition() const noexcept { return partition_; }
  const std::vector<TrajectoryTableEntry>& entries() const noexcept { return entries_; }
  // The entry of a planned region (std::out_of_range if `region` is not one).
  const TrajectoryTableEntry& entry(int region) const;

 private:
  WorkspacePartition partition_;
  std::vector<TrajectoryTableEntry> entries_;
};

}  // namespace cosim
