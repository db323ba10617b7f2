// The gain table of AI Memo 617 section 6.3 (gain_table.hpp) on the workspace partition
// (workspace_partition.hpp): figure 6-5's main components, the quadrant rule checked on the
// memo's own table 6-3 and on our designs, lookups against direct designs, file round trip.
// Units: G in A/rad and A s/rad, angles in rad.

#include "gain_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>

#include "full_tendon_model.hpp"
#include "memo_gain_tables.hpp"

namespace cosim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TendonGain to_gain(const memo617::Gain& g) {
  TendonGain m;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 6; ++j)
      m(i, j) = g[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  }
  return m;
}

TEST(WorkspacePartition, MemoReadingOfFigure64HasTheTable61PositionsAsCenters) {
  const WorkspacePartition p = WorkspacePartition::memo_figure_6_4();
  ASSERT_EQ(p.region_count(), 9);
  EXPECT_EQ(p.to_string(), "15:1,45:8");
  EXPECT_EQ(WorkspacePartition::parse(p.to_string()), p);
  // Section 6.3 stores positions 1, 3, 5, 6 of table 6-1: (0, 0), (30, 45), (30, 0), (30, 90).
  EXPECT_EQ(p.region(0).center.alpha, 0.0);
  for (auto [beta, region] : {std::pair{0.0, 1}, {45.0, 2}, {90.0, 3}, {135.0, 4}, {315.0, 8}}) {
    const WorkspaceRegion g = p.region(region);
    EXPECT_NEAR(g.center.alpha, 30.0 * kDeg, 1e-12);
    EXPECT_NEAR(g.center.beta, beta * kDeg, 1e-12) << region;
    EXPECT_EQ(p.locate(g.center), region);
  }
  EXPECT_EQ(p.locate(TendonPolarSetpoint{10.0 * kDeg, 200.0 * kDeg, 0.0}), 0);
  EXPECT_EQ(p.locate(TendonPolarSetpoint{20.0 * kDeg, 350.0 * kDeg, 0.0}), 1);  // centered on 0
  EXPECT_EQ(p.locate(TendonPolarSetpoint{45.0 * kDeg, 67.4 * kDeg, 0.0}), 2);
  EXPECT_THROW(p.locate(TendonPolarSetpoint{50.0 * kDeg, 0.0, 0.0}), std::out_of_range);
  // Section 6.2's mirrors: theta -> -theta is beta -> -beta, phi -> -phi is beta -> pi - beta.
  EXPECT_EQ(p.mirror(2, true, false), 8);  // 45 -> 315
  EXPECT_EQ(p.mirror(2, false, true), 4);  // 45 -> 135
  EXPECT_EQ(p.mirror(2, true, true), 6);   // 45 -> 225
  EXPECT_EQ(p.mirror(1, false, true), 5);  // 0 -> 180
  EXPECT_EQ(p.mirror(0, true, true), 0);
  EXPECT_THROW(WorkspacePartition::parse("15:3,45:8"), std::invalid_argument);
  EXPECT_THROW(WorkspacePartition::parse("45:1,15:8"), std::invalid_argument);
  EXPECT_THROW(WorkspacePartition::parse("15-1"), std::invalid_argument);
}

TEST(GainTable, Figure65MainComponentsAndTheQuadrantRuleOnTable63) {
  // Figure 6-5: g11 g21 g14 g24, g32 g42 g35 g45, g_i3 and g_i6: 16 of the 24.
  EXPECT_EQ(main_gain_mask().sum(), 16.0);
  EXPECT_TRUE(is_main_gain_component(0, 0) && is_main_gain_component(1, 3));
  EXPECT_TRUE(is_main_gain_component(2, 1) && is_main_gain_component(3, 4));
  EXPECT_TRUE(is_main_gain_component(3, 2) && is_main_gain_component(0, 5));
  EXPECT_FALSE(is_main_gain_component(0, 1) || is_main_gain_component(2, 0));
  // The rule maps the memo's quadrant I onto its quadrant III and II onto IV (table 6-3) to
  // the printed digits (5 significant: 2e-4 of the largest gain; III's g34 prints -3.3459e-02
  // against I's 3.3458e-02).
  const TendonGain q1 = to_gain(memo617::kTable63[0].G), q2 = to_gain(memo617::kTable63[1].G);
  const TendonGain q3 = to_gain(memo617::kTable63[2].G), q4 = to_gain(memo617::kTable63[3].G);
  const double d13 = (reflect_gain_quadrant(q1) - q3).cwiseAbs().maxCoeff();
  const double d24 = (reflect_gain_quadrant(q2) - q4).cwiseAbs().maxCoeff();
  std::printf("  table 6-3: |rule(I) - III| = %.2e, |rule(II) - IV| = %.2e (max |G| %.2f)\n", d13,
              d24, q1.cwiseAbs().maxCoeff());
  EXPECT_LT(d13, 2e-4 * q1.cwiseAbs().maxCoeff());
  EXPECT_LT(d24, 0.01 * q2.cwiseAbs().maxCoeff());  // "to a first approximation"
  EXPECT_EQ(reflect_gain_quadrant(reflect_gain_quadrant(q2)), q2);
}

class GainTableDesign : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new FullTendonModel();
    table_ = new GainTable(GainTable::build(*model_, WorkspacePartition::memo_figure_6_4()));
  }
  static void TearDownTestSuite() {
    delete table_;
    delete model_;
  }
  static FullTendonModel* model_;
  static GainTable* table_;
};
FullTendonModel* GainTableDesign::model_ = nullptr;
GainTable* GainTableDesign::table_ = nullptr;

// Designed: the upright disk and the 4 ring regions centered at beta = 0, 45, 90, 135 deg.
TEST_F(GainTableDesign, DesignsQuadrantsOneAndTwoAndReflectsThreeAndFour) {
  EXPECT_EQ(GainTable::designed_regions(table_->partition(), true),
            (std::vector<int>{0, 1, 2, 3, 4}));
  // The rule against direct designs at the quadrant 3/4 centers: our model is point-symmetric
  // under (theta, phi) -> (-theta, -phi) with u1 <-> u2, u3 <-> u4, so the rule is exact up to
  // the design's numerics (the memo's table 6-3 shows the same to its printed digits).
  for (int region : {5, 6, 7, 8}) {
    const WorkspaceRegion g = table_->partition().region(region);
    const TendonLqrDesign direct = design_tendon_lqr(*model_, g.center_joint);
    GainTableOptions o;
    o.main_from_upright = false;
    const GainTable own(table_->partition(), o, table_->upright(), table_->entries());
    const GainLookup l = own.gain(g.center_joint.theta, g.center_joint.phi);
    EXPECT_TRUE(l.reflected);
    EXPECT_EQ(l.source_region, table_->partition().mirror(region, true, true));
    const double d = (l.G - direct.G).cwiseAbs().maxCoeff();
    std::printf("  region %d (beta %.0f deg): |rule G - direct G| = %.2e\n", region,
                g.center.beta / kDeg, d);
    EXPECT_LT(d, 1e-6 * direct.G.cwiseAbs().maxCoeff());
  }
}

// The memo's lookup (main components of the upright design, cross components of the region's
// center, quadrant rule) at targets off the centers in all four quadrants: u_f is the exact
// target's (section 6.4), the main components are upright's, and the looked-up G still
// stabilises the linearization at the exact target. Printed: how far each component group is
// from a direct design there.
TEST_F(GainTableDesign, LookupStabilisesTheExactTargetInEveryQuadrant) {
  const TendonGain mask = main_gain_mask();
  for (double beta : {20.0, 60.0, 100.0, 170.0, 200.0, 250.0, 290.0, 340.0}) {
    for (double alpha : {10.0, 25.0, 40.0}) {
      const TendonJointSetpoint t = to_joint(TendonPolarSetpoint{alpha * kDeg, beta * kDeg, 0.0});
      const GainLookup l = table_->lookup(*model_, t);
      const TendonSteadyState s = steady_state_control(*model_, t);
      EXPECT_NEAR(l.u_f[0], s.u_f.I1, 1e-12);
      EXPECT_NEAR(l.u_f[3], s.u_f.I4, 1e-12);
      EXPECT_EQ(mask.cwiseProduct(l.G), mask.cwiseProduct(table_->upright()));
      const TendonLqrDesign direct = design_tendon_lqr(*model_, t);
      const Eigen::Matrix<double, 6, 6> acl = direct.linear.A - direct.linear.B * l.G;
      const double max_re = acl.eigenvalues().real().maxCoeff();
      const double main_err = (mask.cwiseProduct(l.G - direct.G)).cwiseAbs().maxCoeff();
      const double cross_err =
          ((TendonGain::Ones() - mask).cwiseProduct(l.G - direct.G)).cwiseAbs().maxCoeff();
      std::printf(
          "  (alpha %4.1f, beta %5.1f): region %d%s, max Re(eig) %.3f 1/s, |dG| main "
          "%.3f cross %.3f\n",
          alpha, beta, l.region, l.reflected ? " (rule)" : "", max_re, main_err, cross_err);
      EXPECT_LT(max_re, 0.0);
    }
  }
}

TEST_F(GainTableDesign, SavesAndLoads) {
  const auto path = std::filesystem::temp_directory_path() / "cosim_gain_table_test.json";
  table_->save(path.string());
  const GainTable back = GainTable::load(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(back.partition(), table_->partition());
  EXPECT_EQ(back.entries().size(), table_->entries().size());
  for (double beta : {10.0, 100.0, 190.0, 280.0}) {
    const TendonJointSetpoint t = to_joint(TendonPolarSetpoint{30.0 * kDeg, beta * kDeg, 0.0});
    EXPECT_EQ(back.gain(t.theta, t.phi).G, table_->gain(t.theta, t.phi).G);
  }
  EXPECT_THROW(GainTable::from_json(nlohmann::json{{"format", "other"}}), std::invalid_argument);
}

}  // namespace
}  // namespace cosim
