// Table 2-1(a): the full-order model (eq. 2.48, appendix B) from rest under I2 = I4 = 4 A,
// I1 = I3 = 0. The printed theta, phi, psi, theta_dot match to the last (4th) decimal up to
// 80 ms. After that the memo's table drifts away from the exact model (at 180 ms by ~0.1 % in
// theta, ~1.4 % in phi, ~5 % in psi, ~11 % in psi_dot); the model is not tuned to those rows.
// The whole table is printed side by side with the differences. SI units.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "full_tendon_model.hpp"
#include "tendon_memo_tables.hpp"
#include "tendon_reference_settings.hpp"
#include "tendon_simulation.hpp"

namespace cosim {
namespace {

std::vector<TendonSample> run() {
  const FullTendonModel model;
  return simulate_constant(model, TendonState{}, TendonCommand{0.0, 4.0, 0.0, 4.0}, 0.180, 0.010,
                           tendon_reference_cvode_settings(), TendonDomainPolicy::kContinue);
}

TEST(TendonFullTable21a, MatchesThePrintedAnglesAndThetaRateTo80ms) {
  const auto table = run();
  ASSERT_EQ(table.size(), tendon_memo::kTable21a.size());
  std::printf(
      "  t(ms) | theta: model memo diff | phi: model memo diff | psi: model memo diff |"
      " theta_dot: model memo diff | phi_dot: model memo diff | psi_dot: model memo diff\n");
  for (std::size_t k = 0; k < table.size(); ++k) {
    const auto& memo = tendon_memo::kTable21a[k];
    const TendonState& x = table[k].state;
    const double got[6] = {x.theta, x.phi, x.psi, x.theta_dot, x.phi_dot, x.psi_dot};
    std::printf("  %5.0f", memo[0]);
    for (int j = 0; j < 6; ++j) {
      std::printf(" | %9.5f %8.4f %+8.5f", got[j], memo[j + 1], got[j] - memo[j + 1]);
    }
    std::printf("%s\n", table[k].violation ? "  <- tendon pushes" : "");
    EXPECT_EQ(table[k].outputs.wrapping, TendonWrapping::kBothWrapped);
    if (memo[0] <= 80.0) {
      for (int j = 0; j < 4; ++j) {
        EXPECT_NEAR(got[j], memo[j + 1], 1.5e-4) << "t = " << memo[0] << " ms, column " << j;
      }
    }
    if (memo[0] <= 10.0) {  // the rates phi_dot, psi_dot agree at first, then drift
      EXPECT_NEAR(got[4], memo[5], 1.5e-4);
      EXPECT_NEAR(got[5], memo[6], 1.5e-4);
    }
  }
}

// Guards the size of the documented drift, so that a change of the model shows up here.
TEST(TendonFullTable21a, LaterRowsDriftByTheDocumentedAmounts) {
  const auto table = run();
  const TendonState& x = table.back().state;
  const auto& memo = tendon_memo::kTable21a.back();
  EXPECT_LT(std::abs(x.theta / memo[1] - 1.0), 0.003);
  EXPECT_LT(std::abs(x.phi / memo[2] - 1.0), 0.03);
  EXPECT_LT(std::abs(x.psi / memo[3] - 1.0), 0.08);
  EXPECT_LT(std::abs(x.psi_dot / memo[6] - 1.0), 0.15);
}

// The exact model needs tendon 3 to push from 140 ms on (the memo's program did not check):
// every such row must carry the violation with the values.
TEST(TendonFullTable21a, ReportsTheSlackTendonOfTheLaterRows) {
  const auto table = run();
  for (const auto& s : table) {
    const bool expected = s.t > 0.135;
    ASSERT_EQ(s.violation.has_value(), expected) << "t = " << s.t;
    if (expected) {
      EXPECT_EQ(s.violation->kind, TendonDomainViolation::Kind::kSlackTendon);
      EXPECT_LT(s.outputs.F[2], 0.0);
      EXPECT_NE(s.violation->description.find("would have to push"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace cosim
