// Steady-state control, AI Memo 617 section 5.4 (eqs. 5.1, 5.14).
#include "tendon_steady_state.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "full_tendon_model.hpp"
#include "reduced_tendon_model.hpp"

namespace cosim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(TendonLqrSteadyState, HoldsTheArmWithSumK) {
  const FullTendonModel model;
  for (double a : {0.0, 15.0, 30.0, 45.0})
    for (double b : {0.0, 45.0, 100.0, 260.0})
      for (double psi : {-30.0, 0.0, 20.0}) {
        const TendonJointSetpoint sp = to_joint({a * kDeg, b * kDeg, psi * kDeg});
        const TendonSteadyState s = steady_state_control(model, sp, 7.0);
        const TendonCommand& u = s.u_f;
        EXPECT_NEAR(u.I1 + u.I2 + u.I3 + u.I4, 7.0, 1e-12);
        EXPECT_LT(s.residual, 1e-10);  // rad/s^2
        // The arm is really at rest: the model's derivatives vanish and every tendon pulls.
        TendonState x;
        x.theta = sp.theta;
        x.phi = sp.phi;
        x.psi = sp.psi;
        const TendonEvaluation e = model.evaluate(x, u);
        EXPECT_FALSE(e.violation.has_value());
        EXPECT_LT(std::abs(e.state_dot.theta_dot) + std::abs(e.state_dot.phi_dot) +
                      std::abs(e.state_dot.psi_dot),
                  1e-10);
      }
}

// Upright: by symmetry I1 = I2 and I3 = I4.
TEST(TendonLqrSteadyState, UprightIsSymmetric) {
  const TendonSteadyState s = steady_state_control(FullTendonModel{}, {0, 0, 0});
  EXPECT_NEAR(s.u_f.I1, s.u_f.I2, 1e-12);
  EXPECT_NEAR(s.u_f.I3, s.u_f.I4, 1e-12);
}

// A sum too small to hold a tilted arm: the error names the negative u_i with its value.
TEST(TendonLqrSteadyState, NegativeComponentIsAClearError) {
  const TendonJointSetpoint sp = to_joint({45 * kDeg, 45 * kDeg, 0.0});
  try {
    steady_state_control(FullTendonModel{}, sp, 1.0);
    FAIL() << "expected TendonSteadyStateError";
  } catch (const TendonSteadyStateError& e) {
    const std::string what = e.what();
    std::printf("%s\n", what.c_str());
    bool named = false;
    for (int i = 0; i < 4; ++i)
      if (e.u_f()[static_cast<std::size_t>(i)] < 0.0) {
        EXPECT_NE(what.find("u_f" + std::to_string(i + 1) + " = "), std::string::npos) << what;
        named = true;
      }
    EXPECT_TRUE(named);
  }
}

TEST(TendonLqrSteadyState, RejectsReducedModelAndSingularAngles) {
  EXPECT_THROW(steady_state_control(ReducedTendonModel{}, {0.1, 0.1, 0}), std::invalid_argument);
  EXPECT_THROW(steady_state_control(FullTendonModel{}, {1.6, 0.0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace cosim
