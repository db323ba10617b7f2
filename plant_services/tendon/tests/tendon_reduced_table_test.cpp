// Table 2-1(b): the reduced-order model (eqs. 2.49-2.62) from rest under I2 = I4 = 4 A,
// I1 = I3 = 0, sampled every 10 ms to 180 ms, matches every printed value to +-1 in the last
// (4th) decimal. SI units.
//
// Tolerance: 1.5e-4 = one unit of the 4th decimal plus the half unit of the memo's own rounding.
// The integration tolerance (rtol 1e-11) is far below that.

#include <gtest/gtest.h>

#include <cstdio>

#include "reduced_tendon_model.hpp"
#include "tendon_memo_tables.hpp"
#include "tendon_reference_settings.hpp"
#include "tendon_simulation.hpp"

namespace cosim {
namespace {

TEST(TendonReducedTable21b, MatchesEveryPrintedValueToTheLastDigit) {
  const ReducedTendonModel model;
  const auto table =
      simulate_constant(model, TendonState{}, TendonCommand{0.0, 4.0, 0.0, 4.0}, 0.180, 0.010,
                        tendon_reference_cvode_settings(), TendonDomainPolicy::kContinue);
  ASSERT_EQ(table.size(), tendon_memo::kTable21b.size());
  std::printf(
      "  t(ms)   theta  memo  diff |   phi  memo  diff | theta_dot  memo  diff |"
      " phi_dot  memo  diff\n");
  for (std::size_t k = 0; k < table.size(); ++k) {
    const auto& memo = tendon_memo::kTable21b[k];
    const TendonState& x = table[k].state;
    EXPECT_NEAR(table[k].t * 1e3, memo[0], 1e-9);
    const double got[4] = {x.theta, x.phi, x.theta_dot, x.phi_dot};
    std::printf("  %5.0f", memo[0]);
    for (int j = 0; j < 4; ++j) {
      std::printf(" | %8.5f %7.4f %+8.5f", got[j], memo[j + 1], got[j] - memo[j + 1]);
      // +-1 in the 4th decimal, plus the rounding of the printed value itself.
      EXPECT_NEAR(got[j], memo[j + 1], 1.5e-4) << "t = " << memo[0] << " ms, column " << j;
    }
    std::printf("%s\n", table[k].violation ? "  <- tendon pushes" : "");
    // The memo's table runs past the point where the model needs a tendon to push: F1 (and F3)
    // < 0 from 160 ms on. The rows still match (the memo did not check), but the model must say.
    if (memo[0] < 155.0) {
      EXPECT_FALSE(table[k].violation.has_value()) << "t = " << memo[0] << " ms";
    } else {
      ASSERT_TRUE(table[k].violation.has_value()) << "t = " << memo[0] << " ms";
      EXPECT_EQ(table[k].violation->kind, TendonDomainViolation::Kind::kSlackTendon);
      EXPECT_LT(table[k].outputs.F[0], 0.0);
    }
  }
}

}  // namespace
}  // namespace cosim
