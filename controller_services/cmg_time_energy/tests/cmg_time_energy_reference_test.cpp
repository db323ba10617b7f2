// Reference test of the time + energy law of NASA CR-66904 section IV-E: as the weighting k_bar
// grows the dead band widens, so the gimbal energy (eq. 25 with k = 0) falls and the time to the
// 1e-5 rad circle (the target of Table II) rises. Closed loop: the eq. (23) plant via
// CmgPlantStepper, 1 ms zero-order-hold steps, the law seeing the exact state, no DDS.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "cmg_energy_time_cost.hpp"
#include "cmg_plant_stepper.hpp"
#include "cmg_time_energy_law.hpp"

namespace cosim {
namespace {

constexpr double kRadius = 1e-5;  // Table II's circle in the x1-x3 plane, rad

struct SweepPoint {
  double k_bar = 0.0;
  double kappa = 0.0;
  double time_to_circle = -1.0;  // first step end with hypot(x1, x3) <= kRadius
  double energy = 0.0;           // eq. (25), k = 0, from 0 to time_to_circle, ft-lb
  double coast_fraction = 0.0;   // fraction of steps with the x axis off (W1 = 0) before it
};

SweepPoint run(double k_bar, double x1, double x2, double h, double t_max) {
  const CmgTimeEnergyLaw law({.k_bar = k_bar});
  CmgPlantStepper plant;
  SweepPoint r{k_bar, law.kappa()};
  std::vector<CmgTrajectorySample> samples;
  CmgState x;
  x.theta_x = x1;
  x.theta_x_dot = x2;
  int coasting = 0;
  const int n = static_cast<int>(std::ceil(t_max / h));
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    const CmgCommand u = law(to_measurement(x));
    samples.push_back({t, x, u});
    // W1 of eq. (27) is alpha_bar sigma1 (eq. 38): the x axis is in its dead band iff W1 = 0.
    const double w1 = (u.u1 * std::sin(x.theta3) + u.u2 * std::cos(x.theta3)) *
                      law.parameters().base.h / law.parameters().base.ix;
    if (std::abs(w1) < 0.5 * law.alpha_bar_x()) ++coasting;
    x = plant.step(x, u, CmgDisturbance{}, t, h);
    if (std::hypot(x.theta_x, x.theta_y) <= kRadius) {
      r.time_to_circle = t + h;
      samples.push_back({t + h, x, CmgCommand{}});
      r.energy = cmg_eq25_cost(samples, 0.0);
      r.coast_fraction = static_cast<double>(coasting) / (k + 1);
      return r;
    }
  }
  return r;
}

// From (x1, x2) = (7.5e-4 rad, 0) (section IV-D's largest disturbance), k_bar in
// {0, 0.01, 0.03, 0.1, 0.3, 1} s/(ft-lb): energy strictly decreasing, time strictly increasing
// (asserted pairwise). Also k_bar = 0 (the time-optimal law) enters within 1.10 s, as the
// time-optimal reference test requires, and the double-integrator time-fuel prediction
// T(kappa) = sqrt(X/alpha_bar) (1/sqrt(1 + 2 kappa) + sqrt(1 + 2 kappa)) to the origin
// bounds the time to the circle within 10 % (the circle is entered a little before the origin).
TEST(CmgTimeEnergyReference, SectionIVE_WeightSweepTradesEnergyForTime) {
  const double ks[] = {0.0, 0.01, 0.03, 0.1, 0.3, 1.0};
  std::vector<SweepPoint> pts;
  const double x1 = 7.5e-4;
  const double a = CmgTimeEnergyLaw{}.alpha_bar_x();
  std::printf("  k_bar [s/ft-lb]   kappa    t_circle [s]  T_theory [s]  energy [ft-lb]  x off\n");
  for (const double k : ks) {
    const SweepPoint p = run(k, x1, 0.0, 1e-3, 10.0);
    const double q = std::sqrt(1.0 + 2.0 * p.kappa);
    const double t_theory = std::sqrt(x1 / a) * (1.0 / q + q);
    std::printf("  %14.3f  %7.3f  %12.3f  %12.3f  %14.5e  %5.3f\n", p.k_bar, p.kappa,
                p.time_to_circle, t_theory, p.energy, p.coast_fraction);
    ASSERT_GT(p.time_to_circle, 0.0) << "k_bar = " << k << " never entered the circle";
    EXPECT_NEAR(p.time_to_circle, t_theory, 0.10 * t_theory) << "k_bar = " << k;
    pts.push_back(p);
  }
  EXPECT_LE(pts.front().time_to_circle, 1.10);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    EXPECT_LT(pts[i].energy, pts[i - 1].energy) << "k_bar = " << pts[i].k_bar;
    EXPECT_GT(pts[i].time_to_circle, pts[i - 1].time_to_circle) << "k_bar = " << pts[i].k_bar;
  }
}

}  // namespace
}  // namespace cosim
