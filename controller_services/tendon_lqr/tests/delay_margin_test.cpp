// Delay margins (delay_margin.hpp) against closed forms, then at the tendon arm's upright
// set-point: the continuous margin and the sampled-data critical delay agree as h -> 0 (a
// zero-order hold adds about h/2 of delay).
#include "delay_margin.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "full_tendon_model.hpp"
#include "tendon_lqr_design.hpp"

namespace cosim {
namespace {

// Four integrators x_i' = u_i under u = -g x (two more states that decay on their own):
// L(s) = g/s, crossover w = g, phase -pi/2, so the delay margin is (pi/2)/g.
struct Integrators {
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 4> B = Eigen::Matrix<double, 6, 4>::Zero();
  Eigen::Matrix<double, 4, 6> G = Eigen::Matrix<double, 4, 6>::Zero();
  explicit Integrators(double g) {
    A(4, 4) = A(5, 5) = -1;
    for (int i = 0; i < 4; ++i) {
      B(i, i) = 1;
      G(i, i) = g;
    }
  }
};

TEST(DelayMargin, IntegratorLoopHasTheClosedFormMargin) {
  const Integrators s(2.0);
  const auto m = continuous_delay_margin(s.A, s.B, s.G);
  EXPECT_NEAR(m.crossover_rad_s, 2.0, 1e-9);
  EXPECT_NEAR(m.delay_margin_s, std::numbers::pi / 4, 1e-9);
}

// With a zero-order hold the loop is x_{k+1} = x_k - a x_{k-D}, a = g h, stable iff
// a < 2 cos(D pi / (2D + 1)) (Levin & May 1976): for a = 0.1, up to D = 15 steps.
TEST(DelayMargin, SampledIntegratorLoopHasTheLevinMayBound) {
  const Integrators s(1.0);
  const auto c = sampled_critical_delay(s.A, s.B, s.G, 0.1, 5.0);
  EXPECT_EQ(c.critical_steps, 15);
  EXPECT_GT(c.critical_delay_s, 1.5);
  EXPECT_LT(c.critical_delay_s, 1.6 + 1e-9);
  EXPECT_LT(sampled_spectral_radius(s.A, s.B, s.G, 0.1, 1.5), 1.0);
  EXPECT_GT(sampled_spectral_radius(s.A, s.B, s.G, 0.1, 1.6), 1.0);
}

TEST(DelayMargin, TendonUprightSampledLoopApproachesTheContinuousMarginMinusHalfAStep) {
  const FullTendonModel model;
  const auto d = design_tendon_lqr(model, {0, 0, 0});
  const double cont = continuous_delay_margin(d.linear.A, d.linear.B, d.G).delay_margin_s;
  for (double h : {0.005, 0.001}) {
    const double crit = sampled_critical_delay(d.linear.A, d.linear.B, d.G, h).critical_delay_s;
    std::printf("h = %.3f s: sampled critical delay %.5f s, continuous margin %.5f s\n", h, crit,
                cont);
    EXPECT_NEAR(crit + h / 2, cont, 0.1 * h);
  }
}

}  // namespace
}  // namespace cosim
