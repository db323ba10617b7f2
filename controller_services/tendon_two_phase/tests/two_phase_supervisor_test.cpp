// The two-phase supervisor of AI Memo 617 section 6.4 alone: phase 1 plays the open-loop cells
// by time, phase 2 (eq. 6.3) starts exactly at t_c + t_f and stays; the state blob round-trips
// and refuses what it cannot continue; bad targets give errors naming the problem.
#include "two_phase_supervisor.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "online_plan_source.hpp"

namespace {

using cosim::SimTimeNs;
using cosim::TendonJointSetpoint;
using cosim::TendonState;
using cosim::TwoPhasePhase;
using cosim::TwoPhasePlan;
using cosim::TwoPhaseSupervisor;

constexpr SimTimeNs kMs = 1'000'000;

// A plan source with a known profile: cell k = (k, 2k, 3k, 4k) / 10 A (so each cell is
// recognisable), `cells` cells of 5 ms, u_f = (1, 2, 3, 1) A and G = a fixed matrix. Counts calls.
class FakeSource final : public cosim::TwoPhasePlanSource {
 public:
  explicit FakeSource(std::size_t cells, const char* mode = "online")
      : cells_(cells), mode_(mode) {}
  const char* mode() const noexcept override { return mode_; }
  TwoPhasePlan plan(const TendonJointSetpoint& target) const override {
    cosim::require_in_working_space(target);
    ++calls;
    TwoPhasePlan p;
    p.target = target;
    p.profile_target = {target.theta, target.phi, 0.0};
    p.profile.dt = 0.005;
    for (std::size_t k = 0; k < cells_; ++k) {
      const double v = static_cast<double>(k) / 10.0;
      p.profile.cells.push_back({v, 2 * v, 3 * v, 4 * v});
    }
    p.u_f = {1.0, 2.0, 3.0, 1.0};
    p.G = Eigen::Matrix<double, 4, 6>::Zero();
    p.G(0, 0) = 10.0;  // u1 = 1 - 10 (theta - theta_f)
    p.G(3, 4) = -5.0;  // u4 = 1 + 5 phi_dot
    return p;
  }
  mutable int calls = 0;

 private:
  std::size_t cells_;
  const char* mode_;
};

const TendonJointSetpoint kTarget{0.3614, 0.3876, 0.0};

TEST(TwoPhaseSupervisor, PlaysTheOpenLoopCellsByTimeThenSwitchesAtTf) {
  auto src = std::make_shared<FakeSource>(10);  // t_f = 50 ms
  TwoPhaseSupervisor sup(src, 4.4);
  const SimTimeNs t_c = 20 * kMs;  // command at 20 ms
  sup.command(kTarget, t_c);
  EXPECT_EQ(sup.phase(), TwoPhasePhase::kOpenLoop);
  EXPECT_EQ(sup.switch_time_ns(), t_c + 50 * kMs);
  const TendonState far{1.0, 1.0, 1.0, 1.0, 1.0, 1.0};  // ignored in phase 1 (open loop)
  // 1 ms steps: cell = floor((t - t_c) / 5 ms).
  for (SimTimeNs t = t_c; t < t_c + 50 * kMs; t += kMs) {
    const auto out = sup.step(t, far);
    const int cell = static_cast<int>((t - t_c) / (5 * kMs));
    ASSERT_EQ(out.phase, TwoPhasePhase::kOpenLoop) << t;
    EXPECT_FALSE(out.switched);
    EXPECT_EQ(out.cell, cell);
    EXPECT_DOUBLE_EQ(out.u.I2, 2.0 * cell / 10.0);
    // Cell 9 asks 3.6 A on I4: within u_max; cell values above u_max would be clamped.
    EXPECT_LE(out.u.I4, 4.4);
  }
  // Exactly at t_c + t_f: phase 2, u = u_f - G dx (eq. 6.3).
  const TendonState x{kTarget.theta + 0.01, kTarget.phi, 0.0, 0.0, 0.2, 0.0};
  const auto sw = sup.step(t_c + 50 * kMs, x);
  EXPECT_EQ(sw.phase, TwoPhasePhase::kRegulate);
  EXPECT_TRUE(sw.switched);
  EXPECT_EQ(sw.cell, -1);
  EXPECT_NEAR(sw.u.I1, 1.0 - 10.0 * 0.01, 1e-12);
  EXPECT_NEAR(sw.u.I4, 1.0 + 5.0 * 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(sw.u.I2, 2.0);
  // It holds: later steps stay in phase 2 and do not switch again.
  const auto later = sup.step(t_c + 500 * kMs, x);
  EXPECT_EQ(later.phase, TwoPhasePhase::kRegulate);
  EXPECT_FALSE(later.switched);
}

TEST(TwoPhaseSupervisor, PhaseTwoClampsToEq513AndReportsIt) {
  auto src = std::make_shared<FakeSource>(0);  // no open loop: straight to the regulator
  TwoPhaseSupervisor sup(src, 4.4);
  sup.command(kTarget, 0);
  EXPECT_EQ(sup.phase(), TwoPhasePhase::kRegulate);
  // theta 0.2 rad above the target: u1 = 1 - 2 = -1 -> 0 A (a tendon cannot push).
  auto out = sup.step(0, {kTarget.theta + 0.2, kTarget.phi, 0, 0, 0, 0});
  EXPECT_EQ(out.u.I1, 0.0);
  EXPECT_EQ(out.saturated[0], cosim::TendonSaturation::kLow);
  // phi_dot = 1 rad/s: u4 = 1 + 5 = 6 -> u_max.
  out = sup.step(kMs, {kTarget.theta, kTarget.phi, 0, 0, 1.0, 0});
  EXPECT_EQ(out.u.I4, 4.4);
  EXPECT_EQ(out.saturated[3], cosim::TendonSaturation::kHigh);
}

TEST(TwoPhaseSupervisor, StepBeforeACommandOrBackInTimeIsRefused) {
  TwoPhaseSupervisor sup(std::make_shared<FakeSource>(4));
  EXPECT_THROW(sup.step(0, {}), std::logic_error);
  sup.command(kTarget, 10 * kMs);
  EXPECT_THROW(sup.step(5 * kMs, {}), std::logic_error);  // before the command
  sup.step(12 * kMs, {});
  EXPECT_THROW(sup.step(11 * kMs, {}), std::logic_error);  // before the last step
  EXPECT_THROW(TwoPhaseSupervisor(nullptr), std::invalid_argument);
  EXPECT_THROW(TwoPhaseSupervisor(std::make_shared<FakeSource>(4), 0.0), std::invalid_argument);
}

TEST(TwoPhaseSupervisorState, BlobRoundTripContinuesTheSameCommandsInBothPhases) {
  auto src = std::make_shared<FakeSource>(10);
  TwoPhaseSupervisor a(src);
  a.command(kTarget, 0);
  for (SimTimeNs t = 0; t <= 17 * kMs; t += kMs) a.step(t, {});
  const auto blob = a.export_state();
  EXPECT_EQ(blob.size(), 56u);
  EXPECT_EQ(blob[4] | (blob[5] << 8), TwoPhaseSupervisor::kStateVersion);

  // A fresh supervisor (no command of its own) takes over: it plans for the blob's target and
  // continues in the same cell; from then on both give identical commands, across the switch.
  TwoPhaseSupervisor b(src);
  b.import_state(blob);
  EXPECT_EQ(b.phase(), TwoPhasePhase::kOpenLoop);
  EXPECT_EQ(b.command_time_ns(), 0);
  ASSERT_NE(b.plan(), nullptr);
  EXPECT_EQ(b.plan()->target.theta, kTarget.theta);
  EXPECT_EQ(b.export_state(), blob);
  const TendonState x{0.35, 0.38, 0.01, 0.1, -0.1, 0.0};
  for (SimTimeNs t = 18 * kMs; t <= 80 * kMs; t += kMs) {
    const auto ua = a.step(t, x), ub = b.step(t, x);
    EXPECT_EQ(ua.phase, ub.phase) << t;
    EXPECT_EQ(ua.switched, ub.switched) << t;
    EXPECT_EQ(ua.cell, ub.cell) << t;
    EXPECT_EQ(ua.u.I1, ub.u.I1) << t;
    EXPECT_EQ(ua.u.I4, ub.u.I4) << t;
  }
  // In phase 2 too.
  TwoPhaseSupervisor c(src);
  c.import_state(a.export_state());
  EXPECT_EQ(c.phase(), TwoPhasePhase::kRegulate);
  EXPECT_EQ(c.step(90 * kMs, x).u.I1, a.step(90 * kMs, x).u.I1);
  // A supervisor that already has the plan for that target does not plan again.
  const int calls = src->calls;
  c.import_state(a.export_state());
  EXPECT_EQ(src->calls, calls);
}

TEST(TwoPhaseSupervisorState, BadBlobsAreRefusedAndLeaveTheSupervisorUnchanged) {
  auto src = std::make_shared<FakeSource>(10);
  TwoPhaseSupervisor a(src);
  a.command(kTarget, 0);
  a.step(7 * kMs, {});
  const auto good = a.export_state();

  TwoPhaseSupervisor b(src);
  auto bad = good;
  bad[0] = 'X';
  EXPECT_THROW(b.import_state(bad), std::invalid_argument);
  bad = good;
  bad[4] = 2;  // version 2
  try {
    b.import_state(bad);
    FAIL() << "version 2 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("version 2"), std::string::npos) << e.what();
  }
  bad = good;
  bad.pop_back();
  EXPECT_THROW(b.import_state(bad), std::invalid_argument);
  bad = good;
  bad[7] = 9;  // phase 9
  EXPECT_THROW(b.import_state(bad), std::invalid_argument);
  EXPECT_EQ(b.phase(), TwoPhasePhase::kIdle);
  EXPECT_EQ(b.plan(), nullptr);

  // Phase 1 of a table-mode supervisor cannot be continued by an online one, nor a profile of
  // another length (the cell index would mean something else).
  TwoPhaseSupervisor table(std::make_shared<FakeSource>(10, "table"));
  EXPECT_THROW(table.import_state(good), std::invalid_argument);
  TwoPhaseSupervisor shorter(std::make_shared<FakeSource>(8));
  EXPECT_THROW(shorter.import_state(good), std::invalid_argument);
  EXPECT_EQ(shorter.phase(), TwoPhasePhase::kIdle);
  // In phase 2 only the target matters: the table-mode one may take over.
  a.step(60 * kMs, {});
  EXPECT_NO_THROW(table.import_state(a.export_state()));
  EXPECT_EQ(table.phase(), TwoPhasePhase::kRegulate);
}

TEST(TwoPhaseTargets, OutsideTheWorkingSpaceOfEq61IsAClearError) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  // alpha = 60 deg > 45 deg.
  const auto far = cosim::to_joint({60 * kDeg, 45 * kDeg, 0.0});
  try {
    cosim::require_in_working_space(far);
    FAIL() << "alpha = 60 deg accepted";
  } catch (const std::invalid_argument& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("eq. (6.1)"), std::string::npos) << w;
    EXPECT_NE(w.find("60.00"), std::string::npos) << w;
  }
  EXPECT_THROW(cosim::require_in_working_space({0.1, 0.1, 50 * kDeg}), std::invalid_argument);
  EXPECT_THROW(cosim::require_in_working_space({1.6, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(cosim::require_in_working_space({NAN, 0.0, 0.0}), std::invalid_argument);
  EXPECT_NO_THROW(cosim::require_in_working_space(cosim::to_joint({45 * kDeg, 10 * kDeg, 0.0})));

  // The supervisor keeps no half-made command when the source refuses.
  TwoPhaseSupervisor sup(std::make_shared<cosim::OnlinePlanSource>());
  EXPECT_THROW(sup.command(far, 0), std::invalid_argument);
  EXPECT_EQ(sup.phase(), TwoPhasePhase::kIdle);
  EXPECT_EQ(sup.plan(), nullptr);
}

TEST(TwoPhaseTargets, OnlineSourceRefusesATargetWithoutAFeasibleSteadyState) {
  // With k = 0.5 A (eq. 5.14) the currents that hold (30, 45) deg would need a negative
  // component: the online source says so before planning.
  cosim::TendonLqrOptions lqr;
  lqr.k = 0.5;
  const cosim::OnlinePlanSource src({}, lqr);
  try {
    src.plan(kTarget);
    FAIL() << "infeasible steady state accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no regulator for this target"), std::string::npos)
        << e.what();
  }
}

}  // namespace
