// Unit tests of Tables A-1 / A-2 (NASA CR-66904 appendix) with the Figure A-1 pi/6 switch, and
// of CmgPolarLaw's command assembly (eqs. 81, 82, 51, 52, 103).
#include "polar_feedback_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "cmg_polar_law.hpp"

namespace cosim {
namespace {

constexpr double kA = std::numbers::pi / 36.0;

TEST(PolarTable, CasesOfTableA1) {
  const double k = -1000.0 / 26.0;
  const double r = 0.02;
  const double curve = r * r / (2.0 * kA);
  auto at = [&](double p, double psi) { return polar_table_a1(p, r, psi, k); };
  EXPECT_EQ(at(0.5 * curve, 0.0).table_case, 1);
  EXPECT_DOUBLE_EQ(at(0.5 * curve, 0.0).w.w1, -kA);
  EXPECT_DOUBLE_EQ(at(0.5 * curve, 0.0).w.w2, -k * r * r * r);  // -K r^3
  EXPECT_EQ(at(0.5 * curve, 0.3).table_case, 2);
  EXPECT_DOUBLE_EQ(at(0.5 * curve, 0.3).w.w2, -kA);
  EXPECT_EQ(at(2.0 * curve, 0.0).table_case, 3);
  EXPECT_DOUBLE_EQ(at(2.0 * curve, 0.0).w.w1, kA);
  EXPECT_EQ(at(2.0 * curve, -1.0).table_case, 4);  // |psi| >= pi/6 (Figure A-1)
  EXPECT_DOUBLE_EQ(at(2.0 * curve, -1.0).w.w1, -kA);
  EXPECT_DOUBLE_EQ(at(2.0 * curve, -1.0).w.w2, kA);
  EXPECT_EQ(at(2.0 * curve, -0.3).table_case, 5);
  EXPECT_DOUBLE_EQ(at(2.0 * curve, -0.3).w.w1, kA);
  EXPECT_EQ(at(curve, 0.3).table_case, 6);
  EXPECT_DOUBLE_EQ(at(curve, 0.3).w.w1, -kA * std::cos(0.3));
  EXPECT_EQ(polar_table_a1(0.0, 0.0, 0.0, k).table_case, 0);
}

TEST(PolarTable, TableA2ReducesToA1AndCompensates) {
  const double k = -1000.0 / 26.0;
  const double r = 0.02, p = 0.1, psi = 0.0;
  const PolarTableResult a1 = polar_table_a1(p, r, psi, k);
  const PolarTableResult a2 = polar_table_a2(p, r, psi, r, 0.0, k * r * r);
  EXPECT_EQ(a1.table_case, a2.table_case);
  EXPECT_DOUBLE_EQ(a1.w.w2, a2.w.w2);
  // Case 6 with eta != 0: w1 = -a cos psi + y10 s sin eta.
  const double curve = r * r / (2.0 * kA);
  const PolarTableResult c6 = polar_table_a2(curve, r, 0.2, 0.03, 0.5, 0.4);
  EXPECT_EQ(c6.table_case, 6);
  EXPECT_DOUBLE_EQ(c6.w.w1, -kA * std::cos(0.2) + 0.4 * 0.03 * std::sin(0.5));
}

TEST(PolarTable, CircularRegionScalesOntoTheCircle) {
  PolarTableParameters t;
  t.region = PolarControlRegion::kCircular;
  const PolarTableResult c = polar_table_a1(0.1, 0.02, 0.3, -38.0, t);  // case 5: (a, -a)
  EXPECT_EQ(c.table_case, 5);
  EXPECT_NEAR(std::hypot(c.w.w1, c.w.w2), kA, 1e-15);
  EXPECT_NEAR(c.w.w1, kA / std::sqrt(2.0), 1e-15);
}

// At rest at x1 > 0 (psi = 0, case 3): w1 = +a along Theta = phi + pi accelerates theta_x toward
// 0, i.e. x2' < 0: with x9 = 0, v1 = W1 I_x/H = u2 must be +a (eq. 28: x2' = -W1), and
// u3 = -(H/I)(x7 u1 + x8 u2) (eq. 26).
TEST(CmgPolarLaw, CommandFromCmgState) {
  const CmgPolarLaw law;
  CmgState x;
  x.theta_x = 7.5e-4;
  const CmgCommand u = law.compute(x);
  EXPECT_EQ(law.table_control(x).table_case, 3);
  EXPECT_NEAR(u.u1, 0.0, 1e-15);
  EXPECT_NEAR(u.u2, kA, 1e-15);
  x.theta1 = 0.01;
  x.theta2 = -0.02;
  const CmgCommand u2 = law(to_measurement(x));
  EXPECT_NEAR(u2.u3, -(1000.0 / 13.0) * (0.01 * u2.u1 - 0.02 * u2.u2), 1e-15);
  EXPECT_THROW(CmgPolarLaw({.i_gimbals = 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace cosim
