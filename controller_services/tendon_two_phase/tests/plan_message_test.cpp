// A TwoPhasePlan across the wire (plan_message.hpp, issue 18): the planner process's plan for
// the Figure 4-1 target (AI Memo 617 section 4.3) survives the TendonPlan message bit for bit,
// and an executor running the received plan gives exactly the single-process supervisor's
// commands (the byte-identity of tendon_move_planner.yaml rests on this). Planning from where
// the arm is (plan_from) is plan() at upright rest, and works from rest at another target.
#include "plan_message.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <stdexcept>

#include "online_plan_source.hpp"
#include "two_phase_supervisor.hpp"

namespace {

using namespace cosim;

constexpr double kDeg = std::numbers::pi / 180.0;

TendonJointSetpoint figure_41_target() {
  return to_joint(TendonPolarSetpoint{30 * kDeg, 45 * kDeg, 0.0});  // (0.3614, 0.3876) rad
}

void expect_same_plan(const TwoPhasePlan& a, const TwoPhasePlan& b) {
  EXPECT_EQ(a.target.theta, b.target.theta);
  EXPECT_EQ(a.target.phi, b.target.phi);
  EXPECT_EQ(a.target.psi, b.target.psi);
  EXPECT_EQ(a.profile.dt, b.profile.dt);
  ASSERT_EQ(a.profile.cells.size(), b.profile.cells.size());
  for (std::size_t c = 0; c < a.profile.cells.size(); ++c) {
    EXPECT_EQ(a.profile.cells[c].I1, b.profile.cells[c].I1) << c;
    EXPECT_EQ(a.profile.cells[c].I2, b.profile.cells[c].I2) << c;
    EXPECT_EQ(a.profile.cells[c].I3, b.profile.cells[c].I3) << c;
    EXPECT_EQ(a.profile.cells[c].I4, b.profile.cells[c].I4) << c;
  }
  EXPECT_EQ(a.u_f.I1, b.u_f.I1);
  EXPECT_EQ(a.u_f.I4, b.u_f.I4);
  EXPECT_TRUE((a.G.array() == b.G.array()).all());
}

TEST(PlanMessage, TheFigure41PlanCrossesBitForBit) {
  const OnlinePlanSource source;
  const TwoPhasePlan made = source.plan(figure_41_target());
  ASSERT_EQ(made.profile.cells.size(), 45u);  // section 4.3: 0.225 s
  const TendonPlan m = to_message(made, {7, 2, 100, 104});
  EXPECT_EQ(m.cells, 45.0);
  EXPECT_EQ(m.currents.size(), 180u);
  EXPECT_EQ(m.t_f, made.profile.t_f());
  const PlanStamp st = stamp_of(m);
  EXPECT_EQ(st.plan_id, 7);
  EXPECT_EQ(st.target_id, 2);
  EXPECT_EQ(st.request_step, 100);
  EXPECT_EQ(st.start_step, 104);
  expect_same_plan(made, from_message(m));
}

TEST(PlanMessage, AnExecutorOfTheReceivedPlanCommandsWhatTheSingleProcessSupervisorDoes) {
  auto source = std::make_shared<const OnlinePlanSource>();
  TwoPhaseSupervisor single(source);
  single.command(figure_41_target(), 0);
  TwoPhaseSupervisor executor(4.4);
  executor.execute(from_message(to_message(source->plan(figure_41_target()), {1, 0, 0, 0})), 0);
  // Any state sequence will do: phase 1 ignores it, phase 2 regulates it; the same for both.
  for (int k = 0; k < 400; ++k) {
    const double s = 0.001 * k;
    const TendonState x{0.36 - s * 0.01, 0.39 + s * 0.02, 0.001 * s, 0.01, -0.02, 0.0};
    const TwoPhaseOutput a = single.step(k * 5'000'000LL, x);
    const TwoPhaseOutput b = executor.step(k * 5'000'000LL, x);
    ASSERT_EQ(a.u.I1, b.u.I1) << k;
    ASSERT_EQ(a.u.I2, b.u.I2) << k;
    ASSERT_EQ(a.u.I3, b.u.I3) << k;
    ASSERT_EQ(a.u.I4, b.u.I4) << k;
    ASSERT_EQ(a.phase, b.phase) << k;
  }
}

TEST(PlanMessage, APlanPastTheBoundOrMalformedIsRefusedNamingIt) {
  TwoPhasePlan long_plan;
  long_plan.profile.cells.assign(kMaxPlanCells + 1, TendonCommand{});
  try {
    to_message(long_plan, {});
    FAIL();
  } catch (const std::length_error& e) {
    EXPECT_NE(std::string(e.what()).find("401 cells"), std::string::npos) << e.what();
  }
  TendonPlan m = to_message(OnlinePlanSource{}.plan(figure_41_target()), {3, 0, 0, 0});
  m.currents.pop_back();
  EXPECT_THROW(from_message(m), std::invalid_argument);
  m.currents.push_back(0.0);
  m.dt = 0.0;
  EXPECT_THROW(from_message(m), std::invalid_argument);
}

TEST(PlanFrom, AtUprightRestItIsThePlanOfSection43) {
  const OnlinePlanSource source;
  expect_same_plan(source.plan(figure_41_target()),
                   source.plan_from(TendonState{}, figure_41_target()));
}

TEST(PlanFrom, FromRestAtOneTargetItPlansTheMoveToAnother) {
  const OnlinePlanSource source;
  const TendonJointSetpoint first = figure_41_target();
  const TendonJointSetpoint second = to_joint(TendonPolarSetpoint{20 * kDeg, 135 * kDeg, 0.0});
  // plan_from throws unless the planner reached the target within its tolerance.
  const TwoPhasePlan p =
      source.plan_from(TendonState{first.theta, first.phi, 0.0, 0.0, 0.0, 0.0}, second);
  EXPECT_GT(p.profile.cells.size(), 10u);
  EXPECT_LT(p.profile.cells.size(), kMaxPlanCells);
  EXPECT_EQ(p.target.theta, second.theta);
}

}  // namespace
