// Chapter 6 of AI Memo 617 on the planner side: the straight-line form of figure 6-3
// (straight_line_profile.hpp) and the trajectory table with the section 6.2 symmetries
// (trajectory_table.hpp). SI units (A, s, rad).
//
// What the memo gives to compare with (figures 4-2, 4-3, 6-1 to 6-4 are not in the OCR text):
//   - section 4.4 / figure 4-2: the figure 4-1 control "can be approximated by straight line
//     segments", the u3-u4 pair being bang-bang with one switch; figure 4-3: the response to the
//     approximation "compares favorably" with the optimal one. Ours: the fitted 3-4 pair is
//     exactly the figure 6-2 form (h = -+u_max, t1 = t2 = the plan's switch cell, t3 = t_f);
//     the reduced model driven by the sampled approximation ends within 0.05 rad (angles) of
//     the target (stated tolerance: what phase 2's LQR takes over from, section 6.4).
//   - section 6.2: "the maximum time step corresponding to t_f is less than 100" (checked on
//     every table entry), and the representation needs "4 real numbers and 7 integer numbers".
//   - section 6.2's exchanges: checked against direct plans of the mirrored targets.

#include "trajectory_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "straight_line_profile.hpp"
#include "time_optimal_planner.hpp"

namespace cosim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(StraightLineProfile, EvaluatesTheFigure63Form) {
  TrajectoryProfile p;
  p.steps = 40;
  p.dt = 0.005;
  p.t_f = 0.2;
  p.u_max = 4.4;
  p.pair12 = {-4.0, 3.0, 10, 20, 30};  // u2 = 4 A, ramp through 0, u1 = 3 A, tail to 0
  p.pair34 = {-5.0, 4.4, 15, 15, 40};  // bang-bang (figure 6-2), h1 clamped to u_max
  EXPECT_EQ(pair_signed_current(p.pair12, p.steps, 5.0), -4.0);
  EXPECT_DOUBLE_EQ(pair_signed_current(p.pair12, p.steps, 15.0), -0.5);
  EXPECT_EQ(pair_signed_current(p.pair12, p.steps, 25.0), 3.0);
  EXPECT_DOUBLE_EQ(pair_signed_current(p.pair12, p.steps, 35.0), 1.5);
  EXPECT_EQ(pair_signed_current(p.pair12, p.steps, 40.0), 0.0);
  const PlanVec u = profile_currents(p, 5 * p.dt);
  EXPECT_EQ(u, (PlanVec{0.0, 4.0, 0.0, 4.4}));
  EXPECT_EQ(profile_cell_currents(p, 25), (PlanVec{3.0, 0.0, 4.4, 0.0}));
  EXPECT_EQ(profile_currents(p, 0.2), (PlanVec{}));  // phase 1 over
  EXPECT_EQ(profile_currents(p, -0.001), (PlanVec{}));
  // Section 6.2's exchanges are sign changes of the pair.
  const TrajectoryProfile m = mirror_profile(p, true, false);
  EXPECT_EQ(profile_cell_currents(m, 5), (PlanVec{4.0, 0.0, 0.0, 4.4}));
  EXPECT_EQ(m.theta_f, -p.theta_f);
  const TrajectoryProfile b = mirror_profile(p, true, true);
  EXPECT_EQ(profile_cell_currents(b, 25), (PlanVec{0.0, 3.0, 0.0, 4.4}));
}

TEST(StraightLineProfile, FitRecoversAProfileItSampled) {
  TrajectoryProfile p;
  p.steps = 36;
  p.t_f = 36 * p.dt;
  p.pair12 = {-3.5, 2.5, 8, 19, 27};
  p.pair34 = {4.4, -4.4, 14, 14, 36};
  const ControlSequence u = sample_profile(p);
  const StraightLinePairProfile f12 = fit_pair_profile(u, TendonPair::k12, p.u_max);
  const StraightLinePairProfile f34 = fit_pair_profile(u, TendonPair::k34, p.u_max);
  EXPECT_EQ(f12.t1, 8);
  EXPECT_EQ(f12.t2, 19);
  EXPECT_EQ(f12.t3, 27);
  EXPECT_NEAR(f12.h1, -3.5, 1e-9);
  EXPECT_NEAR(f12.h2, 2.5, 1e-9);
  EXPECT_EQ(f34.t1, 14);
  EXPECT_EQ(f34.t2, 14);
  EXPECT_EQ(f34.t3, 36);
  EXPECT_NEAR(f34.h1, 4.4, 1e-9);
  TrajectoryProfile q = p;
  q.pair12 = f12, q.pair34 = f34;
  EXPECT_LT(profile_fit_error(q, u).max_abs_all, 1e-9);
}

// Figure 4-1 -> figure 4-2 -> figure 4-3 (see the file comment).
TEST(StraightLineProfileFigure42, ApproximatesTheFigure41Plan) {
  const PlanResult plan = plan_time_optimal(0.3614, 0.3876);
  const TrajectoryProfile p = fit_straight_line_profile(plan);
  const ProfileFitError fe = profile_fit_error(p, plan.controls);
  const PlanVec xf{plan.theta_f, plan.phi_f, 0.0, 0.0};
  const std::vector<PlanVec> xs =
      integrate_states(PlannerDynamics{}, PlanVec{}, sample_profile(p), PlannerGrid{});
  std::printf(
      "  pair12: h1 %+.3f h2 %+.3f t1 %d t2 %d t3 %d; pair34: h1 %+.3f h2 %+.3f t1 %d "
      "t2 %d t3 %d; t_f %d cells\n",
      p.pair12.h1, p.pair12.h2, p.pair12.t1, p.pair12.t2, p.pair12.t3, p.pair34.h1, p.pair34.h2,
      p.pair34.t1, p.pair34.t2, p.pair34.t3, p.steps);
  std::printf("  fit vs plan: rms (%.3f, %.3f, %.3f, %.3f) A, max %.3f A\n", fe.rms[0], fe.rms[1],
              fe.rms[2], fe.rms[3], fe.max_abs_all);
  std::printf(
      "  end state of the approximation - target: (%.4f rad, %.4f rad, %.4f rad/s, "
      "%.4f rad/s); the optimal control's: (%.1e, %.1e)\n",
      xs.back()[0] - xf[0], xs.back()[1] - xf[1], xs.back()[2], xs.back()[3],
      plan.terminal_error[0], plan.terminal_error[1]);
  EXPECT_EQ(p.steps, plan.steps);
  // The 3-4 pair is the figure 6-2 form: u4 at u_max, one switch, u3 at u_max.
  EXPECT_LE(p.pair34.h1, -0.95 * plan.u_max);
  EXPECT_GE(p.pair34.h2, 0.95 * plan.u_max);
  EXPECT_LE(p.pair34.t2 - p.pair34.t1, 1);
  EXPECT_NEAR(p.pair34.t1, plan.bang_bang.switch_cell, 1);
  EXPECT_GE(p.pair34.t3, p.steps - 1);
  EXPECT_LT(fe.rms[2], 0.3);
  EXPECT_LT(fe.rms[3], 0.3);
  // Figure 4-3's "compares favorably", with the tolerance stated above.
  EXPECT_LT(std::abs(xs.back()[0] - xf[0]), 0.05);
  EXPECT_LT(std::abs(xs.back()[1] - xf[1]), 0.05);
  // The refined levels (same integer times) bring the end state to the target: angles within
  // 0.01 rad, rates within 0.05 rad/s (what the table stores).
  const TrajectoryProfile r = refine_profile_levels(p);
  const PlanVec e = profile_terminal_error(r);
  std::printf(
      "  refined: pair12 h %+.3f %+.3f, pair34 h %+.3f %+.3f; end error (%.1e, %.1e rad, "
      "%.1e, %.1e rad/s); fit vs plan max %.3f A\n",
      r.pair12.h1, r.pair12.h2, r.pair34.h1, r.pair34.h2, e[0], e[1], e[2], e[3],
      profile_fit_error(r, plan.controls).max_abs_all);
  EXPECT_EQ(r.pair12.t1, p.pair12.t1);
  EXPECT_EQ(r.pair34.t3, p.pair34.t3);
  EXPECT_LT(std::abs(e[0]), 0.01);
  EXPECT_LT(std::abs(e[1]), 0.01);
  EXPECT_LT(std::abs(e[2]), 0.05);
  EXPECT_LT(std::abs(e[3]), 0.05);
}

class TrajectoryTableMemo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    table_ = new TrajectoryTable(TrajectoryTable::build(WorkspacePartition::memo_figure_6_4()));
  }
  static void TearDownTestSuite() { delete table_; }
  static TrajectoryTable* table_;
};
TrajectoryTable* TrajectoryTableMemo::table_ = nullptr;

TEST_F(TrajectoryTableMemo, PlansTheFirstQuadrantCentersUnder100Steps) {
  EXPECT_EQ(TrajectoryTable::planned_regions(table_->partition()), (std::vector<int>{0, 1, 2, 3}));
  for (const TrajectoryTableEntry& e : table_->entries()) {
    const WorkspaceRegion g = table_->partition().region(e.region);
    std::printf("  region %d (alpha %.0f, beta %.0f deg): %d steps, fit rms %.3f A\n", e.region,
                g.center.alpha / kDeg, g.center.beta / kDeg, e.profile.steps, e.fit.rms_all);
    EXPECT_TRUE(e.reached);
    EXPECT_LT(e.profile.steps, 100);  // section 6.2
    EXPECT_EQ(e.profile.theta_f, g.center_joint.theta);
    EXPECT_EQ(e.profile.phi_f, g.center_joint.phi);
  }
  EXPECT_EQ(table_->entry(0).profile.steps, 0);  // upright center: nothing to move
}

// Section 6.2: a target in quadrant II, III or IV gets its quadrant-I twin's profile with the
// exchanges; checked against a direct plan of the mirrored center. The reduced model is
// symmetric under theta -> -theta with u1 <-> u2 (and phi, u3 <-> u4), so the direct plan has
// the same T_min and, fitted and refined, the same straight-line profile to 1e-4 A (measured:
// ~1e-14). Exception, beta = 180 deg (twin beta = 0, theta_f = 0): the 1-2 pair of both plans
// is round-off around zero, its fit picks between near-ties differently, and the refined levels
// differ by ~0.02 A (measured 0.015); tolerance 0.05 A there.
TEST_F(TrajectoryTableMemo, OtherQuadrantsAreTheMirroredFirstQuadrantProfiles) {
  struct Case {
    double beta_deg;
    bool x12, x34;
  };
  for (const Case c : {Case{135, false, true}, Case{225, true, true}, Case{315, true, false},
                       Case{180, false, true}, Case{270, true, false}}) {
    const TendonJointSetpoint t =
        to_joint(TendonPolarSetpoint{32.0 * kDeg, (c.beta_deg + 7.0) * kDeg, 0.0});
    const TrajectoryLookup l = table_->lookup_detail(t.theta, t.phi);
    EXPECT_EQ(l.exchanged_12, c.x12) << c.beta_deg;
    EXPECT_EQ(l.exchanged_34, c.x34) << c.beta_deg;
    const TrajectoryProfile& twin = table_->entry(l.source_region).profile;
    EXPECT_EQ(l.profile.steps, twin.steps);
    // The exchanges, cell by cell.
    for (int k = 0; k < twin.steps; ++k) {
      const PlanVec a = profile_cell_currents(twin, k), b = profile_cell_currents(l.profile, k);
      EXPECT_EQ(b[0], c.x12 ? a[1] : a[0]);
      EXPECT_EQ(b[1], c.x12 ? a[0] : a[1]);
      EXPECT_EQ(b[2], c.x34 ? a[3] : a[2]);
      EXPECT_EQ(b[3], c.x34 ? a[2] : a[3]);
    }
    // Against a direct plan at the region's center (the mirrored target).
    const WorkspaceRegion g = table_->partition().region(l.region);
    const PlanResult direct = plan_time_optimal(g.center_joint.theta, g.center_joint.phi);
    const TrajectoryProfile dp = refine_profile_levels(fit_straight_line_profile(direct));
    const ProfileFitError d = profile_fit_error(l.profile, sample_profile(dp));
    std::printf(
        "  beta %.0f deg: region %d from %d, direct plan %d steps, table %d; |table - "
        "direct fit| max %.2e A\n",
        c.beta_deg, l.region, l.source_region, direct.steps, l.profile.steps, d.max_abs_all);
    EXPECT_EQ(direct.steps, l.profile.steps);
    EXPECT_NEAR(l.profile.theta_f, g.center_joint.theta, 1e-12);
    EXPECT_NEAR(l.profile.phi_f, g.center_joint.phi, 1e-12);
    EXPECT_LT(d.max_abs_all, c.beta_deg == 180 ? 0.05 : 1e-4);
  }
}

TEST_F(TrajectoryTableMemo, SavesAndLoads) {
  const auto path = std::filesystem::temp_directory_path() / "cosim_trajectory_table_test.json";
  table_->save(path.string());
  const TrajectoryTable back = TrajectoryTable::load(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(back.partition(), table_->partition());
  for (double beta : {10.0, 100.0, 190.0, 280.0}) {
    const TendonJointSetpoint t = to_joint(TendonPolarSetpoint{30.0 * kDeg, beta * kDeg, 0.0});
    EXPECT_EQ(sample_profile(back.lookup(t.theta, t.phi)),
              sample_profile(table_->lookup(t.theta, t.phi)));
  }
  EXPECT_THROW(table_->lookup(0.8, 0.8), std::out_of_range);  // alpha > 45 deg
}

}  // namespace
}  // namespace cosim
