// TablePlanSource::plan_from: a planner process asking the memo's tables for a move from where
// the arm is (issue 18). The tables hold moves from upright rest only (AI Memo 617 section 6.1),
// so a start at rest is exactly plan(target) and any other start is refused with the state.
#include "table_plan_source.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>
#include <string>

#include "full_tendon_model.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const cosim::TablePlanSource& tables() {
  // The partition of figure 6-4 (workspace_partition.hpp): five planned centres, a few seconds.
  static const cosim::TablePlanSource t =
      cosim::TablePlanSource::build(cosim::WorkspacePartition::memo_figure_6_4(),
                                    cosim::PlannerOptions{}, cosim::GainTableOptions{});
  return t;
}

const cosim::TendonJointSetpoint kTarget =
    cosim::to_joint(cosim::TendonPolarSetpoint{30 * kDeg, 45 * kDeg, 0.0});

}  // namespace

TEST(TablePlanFrom, AtUprightRestItIsThePlanOfTheTables) {
  const cosim::TwoPhasePlan a = tables().plan(kTarget);
  cosim::TendonState rest;
  rest.phi_dot = 0.5 * cosim::TablePlanSource::kRestTolerance;  // still at rest
  const cosim::TwoPhasePlan b = tables().plan_from(rest, kTarget);
  ASSERT_EQ(a.profile.cells.size(), b.profile.cells.size());
  ASSERT_GT(a.profile.cells.size(), 30u);
  for (std::size_t c = 0; c < a.profile.cells.size(); ++c) {
    EXPECT_EQ(a.profile.cells[c].I1, b.profile.cells[c].I1) << c;
    EXPECT_EQ(a.profile.cells[c].I4, b.profile.cells[c].I4) << c;
  }
  EXPECT_EQ(a.u_f.I2, b.u_f.I2);
  EXPECT_EQ(a.G, b.G);
  EXPECT_EQ(b.source.rfind("table: region", 0), 0u) << b.source;
}

TEST(TablePlanFrom, AnyOtherStartIsRefusedNamingTheState) {
  cosim::TendonState moved;
  moved.theta = 0.2;  // the arm at a previous target
  try {
    (void)tables().plan_from(moved, kTarget);
    FAIL() << "a start away from upright rest was planned from the tables";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the memo's tables hold moves from upright rest only"), std::string::npos)
        << what;
    EXPECT_NE(what.find("theta = 0.2000"), std::string::npos) << what;
  }
  cosim::TendonState moving;  // upright but not at rest
  moving.psi_dot = 2 * cosim::TablePlanSource::kRestTolerance;
  EXPECT_THROW((void)tables().plan_from(moving, kTarget), std::invalid_argument);
}
