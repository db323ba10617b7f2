// Tendon geometry: the exact length derivatives (forward-mode chain rule, tendon_jet.hpp)
// against central finite differences (tests only), the virtual-work identity between the
// torques of eqs. (2.36)-(2.38) / appendix A and the lengths, and the memo's printed torque
// coefficients. SI units (m, rad, N).

#include "tendon_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace cosim {
namespace {

constexpr double kInsertion = 0.75 * std::numbers::pi;

struct Q {
  double th, ph, ps;
};

// States covering the wrapped case and both unwrapped cases of appendix A.
std::vector<Q> random_states(unsigned seed, int n) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> ang(-1.3, 1.3), twist(-1.6, 1.6);
  std::vector<Q> v;
  for (int i = 0; i < n; ++i) v.push_back({ang(gen), ang(gen), twist(gen)});
  return v;
}

std::array<double, 4> lengths_at(const TendonParameters& p, double th, double ph, double ps,
                                 bool reduced) {
  const TendonGeometry g =
      reduced ? reduced_tendon_geometry(p, th, ph) : full_tendon_geometry(p, th, ph, ps);
  return {g.l[0].v, g.l[1].v, g.l[2].v, g.l[3].v};
}

void check_derivatives(const TendonParameters& p, const Q& q, bool reduced) {
  const TendonGeometry g =
      reduced ? reduced_tendon_geometry(p, q.th, q.ph) : full_tendon_geometry(p, q.th, q.ph, q.ps);
  const double h = 1e-5;
  const auto at = [&](std::array<double, 3> dq) {
    return lengths_at(p, q.th + dq[0], q.ph + dq[1], q.ps + dq[2], reduced);
  };
  for (int a = 0; a < 3; ++a) {
    std::array<double, 3> e{};
    e[static_cast<std::size_t>(a)] = h;
    std::array<double, 3> me{};
    me[static_cast<std::size_t>(a)] = -h;
    const auto lp = at(e), lm = at(me);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(g.l[i].g[static_cast<std::size_t>(a)], (lp[i] - lm[i]) / (2 * h), 1e-8)
          << "dl" << i + 1 << "/dq" << a;
    }
    for (int b = 0; b < 3; ++b) {
      // d2l/dqa dqb as a central difference of the exact gradient.
      std::array<double, 3> eb{};
      eb[static_cast<std::size_t>(b)] = h;
      const TendonGeometry gp =
          reduced ? reduced_tendon_geometry(p, q.th + eb[0], q.ph + eb[1])
                  : full_tendon_geometry(p, q.th + eb[0], q.ph + eb[1], q.ps + eb[2]);
      const TendonGeometry gm =
          reduced ? reduced_tendon_geometry(p, q.th - eb[0], q.ph - eb[1])
                  : full_tendon_geometry(p, q.th - eb[0], q.ph - eb[1], q.ps - eb[2]);
      if (gp.wrapping != g.wrapping || gm.wrapping != g.wrapping) continue;  // at a switch
      for (std::size_t i = 0; i < 4; ++i) {
        const double fd =
            (gp.l[i].g[static_cast<std::size_t>(a)] - gm.l[i].g[static_cast<std::size_t>(a)]) /
            (2 * h);
        EXPECT_NEAR(g.l[i].hess(a, b), fd, 1e-6) << "d2l" << i + 1 << "/dq" << a << "dq" << b;
      }
    }
  }
}

TEST(TendonGeometry, FullLengthDerivativesMatchFiniteDifferencesInEveryWrappingCase) {
  const TendonParameters p;
  int cases[5] = {0, 0, 0, 0, 0};
  for (const Q& q : random_states(1, 300)) {
    if (full_geometry_domain_error(p, q.th, q.ph)) continue;
    const TendonGeometry g = full_tendon_geometry(p, q.th, q.ph, q.ps);
    ++cases[static_cast<int>(g.wrapping)];
    check_derivatives(p, q, false);
  }
  EXPECT_GT(cases[0], 10);  // both wrapped
  EXPECT_GT(cases[1], 10);  // pair 1-2 unwrapped
  EXPECT_GT(cases[2], 10);  // pair 3-4 unwrapped
}

TEST(TendonGeometry, ReducedLengthDerivativesMatchFiniteDifferences) {
  const TendonParameters p;
  for (const Q& q : random_states(2, 100)) check_derivatives(p, q, true);
}

// Omega = A(q) q_dot, eq. (2.41).
std::array<double, 3> omega(const Q& q, const std::array<double, 3>& qd) {
  return {qd[0] * std::cos(q.ps) + qd[1] * std::cos(q.th) * std::sin(q.ps),
          -qd[0] * std::sin(q.ps) + qd[1] * std::cos(q.th) * std::cos(q.ps),
          -qd[1] * std::sin(q.th) + qd[2]};
}

// Power of the tendon torques: sum_i F_i c_i . Omega must equal -sum_i F_i l_i_dot (the
// tensions do work only through the tendon lengths), at random states, rates and tensions.
TEST(TendonGeometry, FullTorquesSatisfyTheVirtualWorkIdentity) {
  const TendonParameters p;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> rate(-5.0, 5.0), tension(0.0, 30.0);
  int n = 0;
  for (const Q& q : random_states(4, 400)) {
    if (full_geometry_domain_error(p, q.th, q.ph)) continue;
    const TendonGeometry g = full_tendon_geometry(p, q.th, q.ph, q.ps);
    const std::array<double, 3> qd{rate(gen), rate(gen), rate(gen)};
    const auto Om = omega(q, qd);
    double power = 0.0, work_rate = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const double F = tension(gen);
      const auto& c = g.moment[i];
      power += F * (c[0] * Om[0] + c[1] * Om[1] + c[2] * Om[2]);
      const double ldot = g.l[i].g[0] * qd[0] + g.l[i].g[1] * qd[1] + g.l[i].g[2] * qd[2];
      work_rate -= F * ldot;
      scale += std::abs(F * ldot);
    }
    EXPECT_NEAR(power, work_rate, 1e-13 * (1.0 + scale)) << to_string(g.wrapping);
    ++n;
  }
  EXPECT_GT(n, 200);
}

TEST(TendonGeometry, ReducedTorquesSatisfyTheVirtualWorkIdentity) {
  const TendonParameters p;
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> rate(-5.0, 5.0), tension(0.0, 30.0);
  for (Q q : random_states(6, 200)) {
    q.ps = 0.0;  // the reduced model is eq. (2.39) at psi = 0
    const TendonGeometry g = reduced_tendon_geometry(p, q.th, q.ph);
    const std::array<double, 3> qd{rate(gen), rate(gen), 0.0};
    const auto Om = omega(q, qd);
    double power = 0.0, work_rate = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const double F = tension(gen);
      power += F * (g.moment[i][0] * Om[0] + g.moment[i][1] * Om[1]);
      work_rate -= F * (g.l[i].g[0] * qd[0] + g.l[i].g[1] * qd[1]);
    }
    EXPECT_NEAR(power, work_rate, 1e-12);
  }
}

// The cross-product moments equal the coefficients printed in eqs. (2.36)-(2.38) (c_ij of
// appendix B), checked for tendons 1 and 3 in the wrapped case and for (A.4)-(A.6), (A.9)-(A.11).
TEST(TendonGeometry, MomentsEqualTheMemosPrintedCoefficients) {
  const TendonParameters p;
  const double rho = p.rho, a = p.a, b = p.b, s = p.s, t = p.t;
  {
    const double th = 0.3, ph = -0.2, ps = 0.1;
    const TendonGeometry g = full_tendon_geometry(p, th, ph, ps);
    ASSERT_EQ(g.wrapping, TendonWrapping::kBothWrapped);
    const double lam = std::acos(rho / (a * std::cos(th)));
    const double sig = ps + lam;
    const double z1 = -a * std::sin(th) +
                      (b + a * std::sin(th)) / (1 + (kInsertion - sig) / std::tan(lam));  // 2.11
    const double L1 = std::sqrt(std::pow(z1 + a * std::sin(th), 2) +
                                rho * rho * std::pow(std::tan(lam), 2));  // 2.12
    EXPECT_NEAR(
        g.moment[0][0],
        (-rho * a * std::sin(th) * std::cos(sig) - z1 * a * std::cos(th) * std::cos(ps)) / L1,
        1e-14);
    EXPECT_NEAR(
        g.moment[0][1],
        (rho * a * std::sin(th) * std::sin(sig) + z1 * a * std::cos(th) * std::sin(ps)) / L1,
        1e-14);
    EXPECT_NEAR(g.moment[0][2], rho * a * std::cos(th) * std::sin(lam) / L1, 1e-14);
    const double k =
        std::sqrt(std::pow(std::cos(ph), 2) + std::pow(std::sin(ph) * std::sin(th), 2));
    const double lamp = std::acos(rho / (s * k));
    const double mu = std::atan(std::tan(ph) * std::sin(th));
    const double sigp = mu - ps + lamp;
    const double sc = s * std::sin(ph) * std::cos(th);
    const double z3 = -sc + (t + sc) / (1 + (kInsertion - sigp) / std::tan(lamp));  // 2.25
    const double L3 = std::sqrt(std::pow(z3 + sc, 2) + rho * rho * std::pow(std::tan(lamp), 2));
    const double sph = std::sin(ph), cph = std::cos(ph), sth = std::sin(th);
    EXPECT_NEAR(
        g.moment[2][0],
        (rho * sc * std::sin(sigp) - z3 * s * (cph * std::sin(ps) - sth * sph * std::cos(ps))) / L3,
        1e-14);
    EXPECT_NEAR(
        g.moment[2][1],
        (-rho * sc * std::cos(sigp) - z3 * s * (cph * std::cos(ps) + sph * sth * std::sin(ps))) /
            L3,
        1e-14);
    EXPECT_NEAR(g.moment[2][2],
                rho * s * (sph * sth * std::cos(lamp + mu) - cph * std::sin(lamp + mu)) / L3,
                1e-14);
  }
  {
    const double th = 0.2, ph = 0.1, ps = 1.0;  // omega + lambda > 3pi/4: (A.1), (A.4)-(A.6)
    const TendonGeometry g = full_tendon_geometry(p, th, ph, ps);
    ASSERT_EQ(g.wrapping, TendonWrapping::kPair12Unwrapped);
    const double L1 = g.l[0].v;
    EXPECT_NEAR(L1 * L1,
                2 * a * b * std::sin(th) + a * a + b * b + rho * rho +
                    std::sqrt(2.0) * rho * a * std::cos(th) * (std::cos(ps) - std::sin(ps)),
                1e-14);
    EXPECT_NEAR(
        g.moment[0][0],
        (rho * a * std::sin(th) / std::sqrt(2.0) - a * b * std::cos(th) * std::cos(ps)) / L1,
        1e-14);
    EXPECT_NEAR(
        g.moment[0][1],
        (rho * a * std::sin(th) / std::sqrt(2.0) + a * b * std::cos(th) * std::sin(ps)) / L1,
        1e-14);
    EXPECT_NEAR(g.moment[0][2],
                rho * a * std::cos(th) * (std::cos(ps) + std::sin(ps)) / std::sqrt(2.0) / L1,
                1e-14);
  }
  {
    const double th = 0.2, ph = 0.1, ps = -1.0;  // omega' + lambda' > 3pi/4: (A.7), (A.9)-(A.11)
    const TendonGeometry g = full_tendon_geometry(p, th, ph, ps);
    ASSERT_EQ(g.wrapping, TendonWrapping::kPair34Unwrapped);
    const double L3 = g.l[2].v;
    const double sph = std::sin(ph), cph = std::cos(ph), sth = std::sin(th), cth = std::cos(th);
    const double sps = std::sin(ps), cps = std::cos(ps);
    EXPECT_NEAR(L3 * L3,
                s * s + t * t + rho * rho + std::sqrt(2.0) * rho * s * cph * (cps + sps) +
                    std::sqrt(2.0) * rho * s * sph * sth * (sps - cps) + 2 * s * t * sph * cth,
                1e-14);
    EXPECT_NEAR(g.moment[2][0],
                (rho * s * sph * cth / std::sqrt(2.0) - t * s * (cph * sps - sph * sth * cps)) / L3,
                1e-14);
    EXPECT_NEAR(g.moment[2][1],
                (rho * s * sph * cth / std::sqrt(2.0) - t * s * (cph * cps + sph * sth * sps)) / L3,
                1e-14);
    EXPECT_NEAR(g.moment[2][2],
                rho * s * (cph * (sps - cps) - sph * sth * (cps + sps)) / std::sqrt(2.0) / L3,
                1e-14);
  }
}

// At the switch omega + lambda = 3pi/4 the wrapped and unwrapped lengths and gradients agree
// (the tendon leaves the rod exactly at Q_i), so the model is continuous there.
TEST(TendonGeometry, LengthsAreContinuousAcrossTheWrappingSwitch) {
  const TendonParameters p;
  const double th = 0.25, ph = 0.15;
  const double lam = std::acos(p.rho / (p.a * std::cos(th)));
  const double ps_switch = kInsertion - lam;
  const TendonGeometry below = full_tendon_geometry(p, th, ph, ps_switch - 1e-9);
  const TendonGeometry above = full_tendon_geometry(p, th, ph, ps_switch + 1e-9);
  ASSERT_EQ(below.wrapping, TendonWrapping::kBothWrapped);
  ASSERT_EQ(above.wrapping, TendonWrapping::kPair12Unwrapped);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(below.l[i].v, above.l[i].v, 1e-9);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(below.l[i].g[k], above.l[i].g[k], 1e-7);
  }
}

}  // namespace
}  // namespace cosim
