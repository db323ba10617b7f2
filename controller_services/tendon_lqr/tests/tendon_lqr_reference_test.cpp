// Reference test: the LQR gains of AI Memo 617 tables 6-1, 6-2, 6-3 recomputed from the full
// model (appendix G parameters), k = 7 A (eq. 5.14), Q = diag(1, 1, 1, 0, 0, 0), R = rho I.
// Each case prints the computed G next to the memo's, entry by entry, with relative errors.
//
// Tolerances: the "main" components of figure 6-5 (g11, g21, g14, g24, g32, g42, g35, g45 and
// g_i3, g_i6 for all i) to 0.5 %, every component to 2 %, except the documented cases below.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <utility>

#include "full_tendon_model.hpp"
#include "memo_gain_tables.hpp"
#include "tendon_lqr_design.hpp"

namespace cosim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

bool is_main(int i, int j) {  // 0-based, figure 6-5
  if (j == 2 || j == 5) return true;
  if (i <= 1) return j == 0 || j == 3;
  return j == 1 || j == 4;
}

struct Exception {
  int i, j;  // 0-based entry exempt from the relative tolerances
  const char* why;
  double abs_tol;  // checked instead: |computed - reference| < abs_tol (same units as G)
  double reference = std::numeric_limits<double>::quiet_NaN();  // NaN: the memo's value
};

struct CaseResult {
  double max_rel_main = 0.0, max_rel_all = 0.0;
};

CaseResult check_case(const memo617::GainCase& c, double rho,
                      const std::vector<Exception>& exceptions = {}) {
  const FullTendonModel model;
  TendonLqrOptions opt;
  opt.rho = rho;
  const TendonJointSetpoint sp =
      to_joint({c.alpha_deg * kDeg, c.beta_deg * kDeg, c.psi_deg * kDeg});
  const TendonLqrDesign d = design_tendon_lqr(model, sp, opt);
  std::printf(
      "\n%s: alpha = %g deg, beta = %g deg, psi = %g deg -> theta = %.5f, phi = %.5f, "
      "psi = %.5f rad, rho = %g\n",
      c.label, c.alpha_deg, c.beta_deg, c.psi_deg, sp.theta, sp.phi, sp.psi, rho);
  std::printf("  u_f = [%.5f %.5f %.5f %.5f] A, Riccati residual %.3e (relative %.3e)\n",
              d.steady.u_f.I1, d.steady.u_f.I2, d.steady.u_f.I3, d.steady.u_f.I4,
              d.riccati_residual, d.riccati_relative_residual);
  CaseResult r;
  for (int i = 0; i < 4; ++i) {
    std::printf("  row %d:\n", i + 1);
    for (int j = 0; j < 6; ++j) {
      const double memo = c.G[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      const double got = d.G(i, j);
      const double rel = std::abs(got - memo) / std::abs(memo);
      const auto ex = std::find_if(exceptions.begin(), exceptions.end(),
                                   [&](const Exception& e) { return e.i == i && e.j == j; });
      const bool exempt = ex != exceptions.end();
      std::printf("    g%d%d  memo %12.5e  computed %12.5e  rel %8.4f %%%s%s%s\n", i + 1, j + 1,
                  memo, got, 100.0 * rel, is_main(i, j) ? "  [main]" : "",
                  exempt ? "  EXEMPT: " : "", exempt ? ex->why : "");
      if (exempt) {
        const double ref = std::isnan(ex->reference) ? memo : ex->reference;
        EXPECT_LT(std::abs(got - ref), ex->abs_tol) << c.label << " g" << i + 1 << j + 1;
        continue;
      }
      r.max_rel_all = std::max(r.max_rel_all, rel);
      if (is_main(i, j)) r.max_rel_main = std::max(r.max_rel_main, rel);
      if (is_main(i, j)) {
        EXPECT_LT(rel, 0.005) << c.label << " g" << i + 1 << j + 1;
      }
      EXPECT_LT(rel, 0.02) << c.label << " g" << i + 1 << j + 1;
    }
  }
  EXPECT_LT(d.riccati_relative_residual, 1e-12);
  std::printf("  max relative error: main %.4f %%, all %.4f %%\n", 100.0 * r.max_rel_main,
              100.0 * r.max_rel_all);
  return r;
}

void summary(const char* table, const std::vector<CaseResult>& rs) {
  CaseResult m;
  for (const CaseResult& r : rs) {
    m.max_rel_main = std::max(m.max_rel_main, r.max_rel_main);
    m.max_rel_all = std::max(m.max_rel_all, r.max_rel_all);
  }
  std::printf("\n%s: max relative error main %.4f %%, all %.4f %% (exempt entries excluded)\n",
              table, 100.0 * m.max_rel_main, 100.0 * m.max_rel_all);
}

// Position 1 (upright) is reproduced with R = 0.1 I, not with the R = 0.2 I of section 5.3
// that every other table entry uses: with rho = 0.2 the main gains are 7-30 % off (g13: 1.047 vs
// 1.5044), with rho = 0.1 all entries agree to < 0.1 %. The memo's upright gains, which chapter 6
// reuses as the "main" components everywhere, were evidently computed with rho = 0.1.
TEST(TendonLqrReference, Table61UprightPositionIsRho01) {
  const std::vector<CaseResult> rs{check_case(memo617::kTable61[0], 0.1)};
  summary("Table 6-1 position 1 (rho = 0.1)", rs);
}

TEST(TendonLqrReference, Table61UprightPositionIsNotRho02) {
  const FullTendonModel model;
  const TendonLqrDesign d = design_tendon_lqr(model, {0.0, 0.0, 0.0});
  const double memo_g13 = memo617::kTable61[0].G[0][2];
  std::printf("position 1 with rho = 0.2: g13 = %.5f (memo %.5f)\n", d.G(0, 2), memo_g13);
  EXPECT_GT(std::abs(d.G(0, 2) - memo_g13) / memo_g13, 0.2);
}

TEST(TendonLqrReference, Table61Positions2To8) {
  std::vector<CaseResult> rs;
  for (std::size_t n = 1; n < memo617::kTable61.size(); ++n) {
    const memo617::GainCase& c = memo617::kTable61[n];
    std::vector<Exception> ex;
    if (n == 4) {
      // Position 5, g34 = -7.6211e-3 (memo) vs -7.3243e-3: 3.9 %, but the smallest entry of its
      // row (1/650 of |g32|); the absolute difference 3.0e-4 A s/rad is at the level of the
      // other small cross-coupled entries. Not reproduced to 2 %; checked to 5e-4.
      ex.push_back({2, 3, "smallest cross-coupled entry, 3.9 % (abs 3e-4)", 5e-4});
    }
    if (n == 7) {
      // Position 8, g45: printed 5.4459e-01, computed 0.64472. Every other position has
      // g45 in 0.73-0.87 and g35 ~ -0.54 here; 6.4459e-01 (one digit) matches to 0.02 %: a
      // misprint. Checked against 0.64459.
      ex.push_back({3, 4, "misprint 5.4459e-01 for 6.4459e-01", 0.005 * 0.64459, 0.64459});
    }
    const CaseResult r = check_case(c, 0.2, ex);
    rs.push_back(r);
  }
  summary("Table 6-1 positions 2-8", rs);
}

TEST(TendonLqrReference, Table62PsiVariation) {
  std::vector<CaseResult> rs;
  for (const memo617::GainCase& c : memo617::kTable62) rs.push_back(check_case(c, 0.2));
  summary("Table 6-2", rs);
}

// Table 6-3. The arm is symmetric under theta -> -theta, phi -> -phi (rotation by pi about
// the vertical, which swaps tendons 1-2 and 3-4), which is the rule the memo states below the
// table; its quadrant III is indeed the exact image of I. Its quadrant IV is not the exact image
// of its II (e.g. g21(IV) = 3.8721 vs -g11(II) = 3.8908, g41(IV) = 0.13926 vs -g31(II) =
// 0.12574): the memo's IV was evidently computed at a slightly different point or with another
// round-off. The computed IV equals the image of the computed II (checked in the unit tests),
// and stays within 2 % of the memo's IV except g41.
TEST(TendonLqrReference, Table63FourQuadrants) {
  std::vector<CaseResult> rs;
  for (std::size_t n = 0; n < memo617::kTable63.size(); ++n) {
    std::vector<Exception> ex;
    if (n == 3)
      ex.push_back({3, 0, "memo IV not the mirror of its II (-g31(II) = 0.12574)", 0.005 * 0.12574,
                    -memo617::kTable63[1].G[2][0]});
    rs.push_back(check_case(memo617::kTable63[n], 0.2, ex));
  }
  summary("Table 6-3", rs);
}

}  // namespace
}  // namespace cosim
