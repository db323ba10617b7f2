#pragma once
// The gain table of AI Memo 617 section 6.3: the LQR gain G (4 x 6, eq. 6.2: u_i = u_bar_i -
// sum_j g_ij x_j) split into main and cross-coupled components (figure 6-5), stored per region
// of the same partition as the trajectory table (workspace_partition.hpp).
//
// Main components (figure 6-5, 1-based): g11, g21, g14, g24 (u1, u2 on theta, theta_dot); g32,
// g42, g35, g45 (u3, u4 on phi, phi_dot); g_i3, g_i6 for every i (psi, psi_dot). "We will
// treat the main components of G to be the same for all positions in the four quadrants, using
// those of the upright position, and store the non-main components" per region.
//
// Quadrant rule (section 6.3, table 6-3): "we can obtain G of the third quadrant from the
// first quadrant, and of the fourth from the second as follows: exchange row 1 and 2, row 3 and
// 4, and change the signs of all the elements except those of columns 3 and 6"
// (reflect_gain_quadrant()). So the cross components are designed for the regions whose
// centers lie in the half 0 <= beta < pi (quadrants 1 and 2: theta > 0, or theta = 0 and
// phi >= 0) and the upright disk; a region of quadrants 3/4 uses its point mirror's
// (theta, phi) -> (-theta, -phi) with the rule.
//
// Lookup (section 6.4): the region of the target gives G as above; u_f is "calculated" for the
// exact target (steady_state_control(), eq. 5.14 with the table's k), not taken from the table.
//
// File format (JSON, save()/load()): {"format": "cosim.tendon.gain_table", "version": 1,
// "partition", "k", "rho", "main_from_upright", "quadrant_rule", "upright": {"G": 4 rows of 6},
// "entries": [{"region", "alpha", "beta", "theta", "phi", "G": 4 rows of 6 (the full design at
// the center), "u_f": 4}, ...]} with one entry per designed region.
//
// Units: G in A/rad and A s/rad, u in A, angles in rad.
//
// CMake: part of cosim_tendon_lqr (as workspace_partition.hpp).

#include <Eigen/Dense>
#include <array>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "tendon_lqr_design.hpp"
#include "tendon_model.hpp"
#include "workspace_partition.hpp"

namespace cosim {

using TendonGain = Eigen::Matrix<double, 4, 6>;

// Figure 6-5: true for a main component (0-based row i = u_{i+1}, column j = x_{j+1}, x =
// (theta, phi, psi, theta_dot, phi_dot, psi_dot)).
bool is_main_gain_component(int row, int col) noexcept;
// 1 at the main components, 0 elsewhere.
TendonGain main_gain_mask();
// The section 6.3 rule: rows 1 <-> 2 and 3 <-> 4 exchanged, every column but 3 and 6 negated.
// It is an involution: reflect_gain_quadrant(reflect_gain_quadrant(G)) == G.
TendonGain reflect_gain_quadrant(const TendonGain& G);

struct GainTableOptions {
  TendonLqrOptions lqr{};         // k, rho, Q of chapter 5 (R = 0.2 I, k = 7 by default)
  bool main_from_upright = true;  // the memo's: main components of the upright design
                                  // everywhere; false: each region's own main components
  bool quadrant_rule = true;      // the memo's: quadrants 3/4 from 1/2 by the rule; false:
                                  // every region designed directly
};

struct GainTableEntry {
  int region = 0;
  TendonJointSetpoint center;   // psi = 0
  TendonGain G;                 // the full LQR design at the center
  std::array<double, 4> u_f{};  // A, steady state at the center (for reference)
};

struct GainLookup {
  std::array<double, 4> u_f{};  // A, at the exact target (section 6.4)
  TendonGain G;                 // by the memo's rule (see above)
  int region = 0;               // the target's region
  int source_region = 0;        // the designed region whose cross components were used
  bool reflected = false;       // the quadrant rule was applied
};

class GainTable {
 public:
  GainTable() = default;
  GainTable(WorkspacePartition partition, GainTableOptions options, TendonGain upright,
            std::vector<GainTableEntry> entries);

  // Designs the upright point and every region that needs a design (all of them when
  // options.quadrant_rule is false). model must be the full model.
  static GainTable build(const TendonModel& full_model, const WorkspacePartition& partition,
                         const GainTableOptions& options = {});
  // The regions build() designs for a partition and options, in index order.
  static std::vector<int> designed_regions(const WorkspacePartition& partition, bool quadrant_rule);

  nlohmann::json to_json() const;
  static GainTable from_json(const nlohmann::json& j);  // std::invalid_argument
  void save(const std::string& path) const;             // std::runtime_error on I/O
  static GainTable load(const std::string& path);

  // G for a target's region by the rule (no model needed). std::out_of_range outside the
  // partition.
  GainLookup gain(double theta, double phi) const;
  // gain() plus u_f = steady_state_control(full_model, target, k) at the exact target (throws
  // what that throws).
  GainLookup lookup(const TendonModel& full_model, const TendonJointSetpoint& target) const;

  const WorkspacePartition& partition() const noexcept { return partition_; }
  const GainTableOptions& options() const noexcept { return options_; }
  const TendonGain& upright() const noexcept { return upright_; }
  const std::vector<GainTableEntry>& entries() const noexcept { return entries_; }

 private:
  WorkspacePartition partition_;
  GainTableOptions options_;
  TendonGain upright_ = TendonGain::Zero();
  std::vector<GainTableEntry> entries_;
};

}  // namespace cosim
