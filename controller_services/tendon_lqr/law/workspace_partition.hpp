#pragma once
// The partition of the working space of AI Memo 617 (eq. 6.1: 0 <= alpha <= pi/4, 0 <= beta <
// 2 pi, |psi| <= pi/4) into regions, each with a representative point, its "center" (section
// 6.4). Both tables of chapter 6 use the same partition ("the partitioning into regions is the
// same as for the open-loop control", section 6.3).
//
// Figure 6-4 (the partition used in the memo's simulation run) did not survive the OCR.
// Decision, from section 6.3: the gains stored are those of "position 1, 3, 5 and 6 and their
// corresponding positions in quadrant 2" (table 6-1: position 1 upright, 3 = (30, 45) deg,
// 5 = (30, 0) deg, 6 = (30, 90) deg). The partition whose centers are exactly these points is a
// central disk alpha < 15 deg with center upright, and one ring 15 deg <= alpha <= 45 deg with
// center alpha = 30 deg cut into 8 sectors of 45 deg centered on beta = 0, 45, ..., 315 deg.
// That is memo_figure_6_4(); finer partitions are rings of any number of even sectors.
//
// A partition is made of rings [alpha_inner, alpha_outer) (the last one closed); each ring is
// one region (sectors == 1) or an even number of equal beta-sectors. With an even count, the
// mirror images of section 6.2 (theta -> -theta is beta -> -beta; phi -> -phi is beta -> pi -
// beta; both is beta -> beta + pi, with theta = asin(sin a sin b), phi = atan2(sin a cos b,
// cos a), tendon_setpoint.hpp) map every region onto a region, which is what lets the tables
// store one quadrant (trajectories) or one half (gains) only.
//
// Units: rad. psi is not part of the partition (section 6.2: the plans use the reduced model,
// where psi is irrelevant; section 6.3: G is taken at psi = 0, table 6-2).

#include <string>
#include <vector>

#include "tendon_setpoint.hpp"

namespace cosim {

struct WorkspaceRing {
  double alpha_outer = 0.0;  // rad, outer edge; the inner edge is the previous ring's outer edge
                             // (0 for the first ring)
  int sectors = 1;           // 1, or an even number of equal beta-sectors
};

struct WorkspaceRegion {
  int index = 0;  // 0 .. region_count() - 1, ring-major, sectors by beta
  int ring = 0, sector = 0;
  double alpha_inner = 0.0, alpha_outer = 0.0;  // rad
  double beta_begin = 0.0, beta_end = 0.0;      // rad (beta_begin may be negative: a sector
                                                // centered on beta = 0 spans [-w/2, w/2))
  TendonPolarSetpoint center;                   // the representative point, psi = 0
  TendonJointSetpoint center_joint;             // the same point in (theta, phi), psi = 0
};

class WorkspacePartition {
 public:
  WorkspacePartition() = default;
  // rings must have increasing alpha_outer > 0 and sectors == 1 or even (std::invalid_argument).
  // centered_sectors: sector 0 is centered on beta = 0 (the memo's reading, positions 5 and 6
  // of table 6-1 are centers); false: sector 0 starts at beta = 0.
  explicit WorkspacePartition(std::vector<WorkspaceRing> rings, bool centered_sectors = true);

  // The reading of figure 6-4 above: rings {15 deg: 1 sector, 45 deg: 8 sectors}, centered.
  static WorkspacePartition memo_figure_6_4();
  // Text form (the tool's --partition): "15:1,45:8" = comma-separated OUTER_DEG:SECTORS rings,
  // optionally followed by ";edges" for sectors starting at beta = 0 (default: centered).
  // Throws std::invalid_argument naming the bad part.
  static WorkspacePartition parse(const std::string& text);
  std::string to_string() const;  // the text form, parse(to_string()) == *this

  const std::vector<WorkspaceRing>& rings() const noexcept { return rings_; }
  bool centered_sectors() const noexcept { return centered_; }
  double alpha_max() const noexcept;  // rad, the outer edge of the last ring
  int region_count() const noexcept;
  WorkspaceRegion region(int index) const;  // std::out_of_range

  // The region holding a point. beta is taken modulo 2 pi; alpha must be in [0, alpha_max()]
  // (std::out_of_range otherwise; a tolerance of 1e-12 rad on the edge).
  int locate(const TendonPolarSetpoint& p) const;
  int locate(const TendonJointSetpoint& j) const;  // via to_polar()

  // The region that is the mirror image of `index` under theta -> -theta and/or phi -> -phi
  // (section 6.2). mirror(i, false, false) == i.
  int mirror(int index, bool negate_theta, bool negate_phi) const;

 private:
  std::vector<WorkspaceRing> rings_;
  bool centered_ = true;
};

bool operator==(const WorkspacePartition& a, const WorkspacePartition& b);

}  // namespace cosim
