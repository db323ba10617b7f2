// Domain violations (|theta| or |phi| >= pi/2, a tendon that would have to push) are reported
// with the values, and the caller's policy decides between stop and continue. SI units.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "full_tendon_model.hpp"
#include "reduced_tendon_model.hpp"
#include "tendon_simulation.hpp"

namespace cosim {
namespace {

TEST(TendonDomain, SingularAngleIsReportedWithTheValuesByBothModels) {
  const FullTendonModel full;
  const ReducedTendonModel reduced;
  for (const TendonModel* m :
       {static_cast<const TendonModel*>(&full), static_cast<const TendonModel*>(&reduced)}) {
    TendonState x;
    x.theta = 0.5 * std::numbers::pi;
    x.phi = 0.25;
    const TendonEvaluation e = m->evaluate(x, TendonCommand{});
    ASSERT_TRUE(e.violation.has_value()) << m->name();
    EXPECT_EQ(e.violation->kind, TendonDomainViolation::Kind::kSingularAngle);
    EXPECT_DOUBLE_EQ(e.violation->theta, x.theta);
    EXPECT_DOUBLE_EQ(e.violation->phi, 0.25);
    EXPECT_NE(e.violation->description.find("theta = 1.57079633"), std::string::npos)
        << e.violation->description;
    EXPECT_TRUE(std::isnan(e.state_dot.theta_dot));
    // Neither policy can continue from a singular state.
    EXPECT_THROW(m->derivatives(x, {}, TendonDomainPolicy::kStop), TendonDomainError);
    EXPECT_THROW(m->derivatives(x, {}, TendonDomainPolicy::kContinue), TendonDomainError);
    x.theta = 0.1;
    x.phi = -2.0;
    EXPECT_TRUE(m->evaluate(x, TendonCommand{}).violation.has_value()) << m->name();
  }
}

// With no current the arm falls under gravity towards theta < 0; tendon 1 shortens with
// l1_ddot < 0, and only a pushing tendon could accelerate motor 1 to reel it in (eq. 2.42).
TEST(TendonDomain, PushingTendonIsReportedWithTheTensions) {
  const FullTendonModel full;
  const ReducedTendonModel reduced;
  for (const TendonModel* m :
       {static_cast<const TendonModel*>(&full), static_cast<const TendonModel*>(&reduced)}) {
    TendonState x;
    x.theta = -0.5;
    const TendonCommand u{0.0, 0.0, 0.0, 0.0};
    const TendonEvaluation e = m->evaluate(x, u);
    ASSERT_TRUE(e.violation.has_value()) << m->name();
    const TendonDomainViolation& v = *e.violation;
    EXPECT_EQ(v.kind, TendonDomainViolation::Kind::kSlackTendon);
    ASSERT_GE(v.tendon, 1);
    const double Fi = v.F[static_cast<std::size_t>(v.tendon - 1)];
    EXPECT_LT(Fi, 0.0);
    EXPECT_EQ(v.F, e.outputs.F);
    EXPECT_EQ(v.tendon, 1);
    EXPECT_DOUBLE_EQ(v.theta, -0.5);
    EXPECT_NE(v.description.find("would have to push"), std::string::npos) << v.description;
    // Stop: throws with the same description; continue: returns the computed derivatives.
    try {
      m->derivatives(x, u, TendonDomainPolicy::kStop);
      ADD_FAILURE() << "no throw";
    } catch (const TendonDomainError& err) {
      EXPECT_EQ(std::string(err.what()), v.description);
      EXPECT_EQ(err.violation().tendon, v.tendon);
    }
    const TendonState xd = m->derivatives(x, u, TendonDomainPolicy::kContinue);
    EXPECT_DOUBLE_EQ(xd.theta_dot, e.state_dot.theta_dot);
    EXPECT_FALSE(std::isnan(xd.theta_dot));
  }
}

TEST(TendonDomain, RestWithZeroCurrentIsInsideTheDomain) {
  const FullTendonModel full;
  const ReducedTendonModel reduced;
  EXPECT_FALSE(full.evaluate({}, {}).violation.has_value());
  EXPECT_FALSE(reduced.evaluate({}, {}).violation.has_value());
}

TEST(TendonDomain, StepperStopsOrContinuesAsTheCallerChooses) {
  const ReducedTendonModel model;
  TendonState x;
  x.theta = -0.5;
  const TendonCommand u{};
  TendonPlantStepper stop(model, default_tendon_cvode_settings(), TendonDomainPolicy::kStop);
  EXPECT_THROW(stop.step(x, u, 0.0, 0.005), TendonDomainError);
  TendonPlantStepper go(model, default_tendon_cvode_settings(), TendonDomainPolicy::kContinue);
  const TendonStepResult r = go.step(x, u, 0.0, 0.005);
  ASSERT_TRUE(r.violation.has_value());
  EXPECT_EQ(r.violation->kind, TendonDomainViolation::Kind::kSlackTendon);
  EXPECT_LT(r.state.theta_dot, 0.0);  // it did integrate: the arm falls
}

TEST(TendonDomain, SimulationWithStopEndsAtTheFirstViolatingSample) {
  // Table 2-1(b) needs tendon 1 to push from 160 ms on (see the reference test).
  const ReducedTendonModel model;
  const auto table = simulate_constant(model, {}, {0.0, 4.0, 0.0, 4.0}, 0.180, 0.010);
  ASSERT_EQ(table.size(), 17u);
  EXPECT_NEAR(table.back().t, 0.160, 1e-12);
  ASSERT_TRUE(table.back().violation.has_value());
  // F1 = -0.098 N and F3 = -0.646 N there: tendon 3 is the most negative.
  EXPECT_EQ(table.back().violation->tendon, 3);
  EXPECT_LT(table.back().violation->F[0], 0.0);
  for (std::size_t k = 0; k + 1 < table.size(); ++k) EXPECT_FALSE(table[k].violation);
}

TEST(TendonDomain, SingularAngleInsideAStepThrows) {
  const ReducedTendonModel model;
  TendonState x;
  x.theta = 1.55;
  x.theta_dot = 50.0;  // crosses pi/2 within the step
  TendonPlantStepper go(model, default_tendon_cvode_settings(), TendonDomainPolicy::kContinue);
  EXPECT_THROW(go.step(x, {0.0, 4.0, 0.0, 4.0}, 0.0, 0.005), TendonDomainError);
}

}  // namespace
}  // namespace cosim
