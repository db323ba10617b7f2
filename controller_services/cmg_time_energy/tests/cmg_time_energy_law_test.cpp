// Unit tests of the time + energy dead-zone law (NASA CR-66904 section IV-E).
#include "cmg_time_energy_law.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "cmg_time_optimal_law.hpp"

namespace cosim {
namespace {

CmgState random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-1e-3, 1e-3);
  std::uniform_real_distribution<double> rate(-2e-3, 2e-3);
  std::uniform_real_distribution<double> gimbal(-0.05, 0.05);
  std::uniform_real_distribution<double> outer(-0.5, 0.5);
  CmgState x;
  x.theta_x = angle(rng);
  x.theta_x_dot = rate(rng);
  x.theta_y = angle(rng);
  x.theta_y_dot = rate(rng);
  x.theta_z = angle(rng);
  x.theta_z_dot = rate(rng);
  x.theta1 = gimbal(rng);
  x.theta2 = gimbal(rng);
  x.theta3 = outer(rng);
  x.theta3_dot = outer(rng);
  return x;
}

// k_bar = 0 removes the dead zone: the same commands as CmgTimeOptimalLaw (bit for bit) at
// 20000 random states, for both readings of the eq. (38) denominator.
TEST(CmgTimeEnergyLaw, ZeroWeightIsTheTimeOptimalLaw) {
  for (const SwitchingDenominator form :
       {SwitchingDenominator::kDerived, SwitchingDenominator::kAsPrinted}) {
    CmgTimeOptimalLawParameters base;
    base.denominator = form;
    const CmgTimeOptimalLaw time_optimal(base);
    const CmgTimeEnergyLaw law({.base = base, .k_bar = 0.0});
    EXPECT_EQ(law.kappa(), 0.0);
    std::mt19937 rng(42);
    for (int i = 0; i < 10000; ++i) {
      const CmgState x = random_state(rng);
      ASSERT_EQ(law.compute(x), time_optimal.compute(x)) << "state " << i;
      ASSERT_EQ(law(to_measurement(x)), time_optimal(to_measurement(x)));
    }
  }
}

TEST(CmgTimeEnergyLaw, KappaIsTwoKbarHAlphaSquared) {
  const CmgTimeEnergyLaw law({.k_bar = 0.1});
  const double alpha = CmgTimeOptimalLawParameters{}.alpha;
  EXPECT_DOUBLE_EQ(law.kappa(), 2.0 * 0.1 * 1000.0 * alpha * alpha);
  EXPECT_DOUBLE_EQ(law.dead_zone_factor(), 1.0 + 4.0 * law.kappa());
}

// On the x axis alone (x9 = 0, gimbals at rest so eps = 0), u2 = alpha sigma1 (eq. 41):
// bang beyond gamma_k, off between gamma_k and gamma_0, braking past gamma_0.
TEST(CmgTimeEnergyLaw, DeadBandBetweenTheTwoCurves) {
  const CmgTimeEnergyLaw law({.k_bar = 0.1});
  const double a = law.alpha_bar_x();
  const double f = law.dead_zone_factor();
  const double alpha = law.parameters().base.alpha;
  const double v = -1e-3;  // moving toward 0 from x1 > 0
  const double on_gamma0 = v * v / (2.0 * a);
  const double on_gammak = f * on_gamma0;
  auto u2_at = [&](double x1, double x2) {
    CmgState x;
    x.theta_x = x1;
    x.theta_x_dot = x2;
    return law.compute(x);
  };
  EXPECT_EQ(u2_at(1.01 * on_gammak, v).u2, alpha);  // still far: accelerate toward 0
  const CmgCommand coast = u2_at(0.5 * (on_gamma0 + on_gammak), v);
  EXPECT_EQ(coast.u1, 0.0);
  EXPECT_EQ(coast.u2, 0.0);
  EXPECT_EQ(coast.u3, 0.0);
  EXPECT_EQ(u2_at(0.99 * on_gamma0, v).u2, -alpha);              // past gamma_0: brake
  EXPECT_EQ(u2_at(1e-4, 1e-4).u2, alpha);                        // moving away: bang, no dead zone
  EXPECT_EQ(u2_at(-0.5 * (on_gamma0 + on_gammak), -v).u2, 0.0);  // mirror band
  // The time-optimal law would bang inside the band.
  CmgState x;
  x.theta_x = 0.5 * (on_gamma0 + on_gammak);
  x.theta_x_dot = v;
  EXPECT_EQ(CmgTimeOptimalLaw{}.compute(x).u2, alpha);
}

TEST(CmgTimeEnergyLaw, RejectsNegativeWeightAndBadBase) {
  EXPECT_THROW(CmgTimeEnergyLaw({.k_bar = -1.0}), std::invalid_argument);
  CmgTimeOptimalLawParameters bad;
  bad.alpha = 0.0;
  EXPECT_THROW(CmgTimeEnergyLaw({.base = bad}), std::invalid_argument);
}

}  // namespace
}  // namespace cosim
