#include "cosim/orchestrator/cmg_run_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

cosim::CsvTable state_table(const std::vector<std::pair<double, double>>& theta_xy) {
  cosim::CsvTable t;
  t.header = {"step",    "t",           "theta_x", "theta_x_dot", "theta_y", "theta_y_dot",
              "theta_z", "theta_z_dot", "theta1",  "theta2",      "theta3",  "theta3_dot"};
  for (std::size_t k = 0; k < theta_xy.size(); ++k)
    t.rows.push_back({double(k), 0.1 * double(k), theta_xy[k].first, 0, theta_xy[k].second, 0, 0, 0,
                      0.01 * double(k), -0.02, 0, 0.5});
  return t;
}

}  // namespace

TEST(CmgRunMetrics, SettleTimeIsEnterAndStay) {
  // Outside, inside, outside again, then inside for good: settles at the 4th row (t = 0.3).
  const auto t = state_table({{1e-4, 0}, {1e-6, 0}, {0, 2e-5}, {1e-6, 1e-6}, {0, 0}});
  const auto m = cosim::compute_cmg_metrics(t, nullptr, {});
  ASSERT_TRUE(m.settle_time_s.has_value());
  EXPECT_DOUBLE_EQ(*m.settle_time_s, 0.30000000000000004);
  EXPECT_DOUBLE_EQ(m.max_abs_theta_x, 1e-4);
  EXPECT_DOUBLE_EQ(m.max_abs_theta_y, 2e-5);
  EXPECT_DOUBLE_EQ(m.peak_abs_theta1, 0.04);
  EXPECT_DOUBLE_EQ(m.peak_abs_theta2, 0.02);
  EXPECT_FALSE(m.energy_eq25.has_value());
}

TEST(CmgRunMetrics, NeverSettledAndMaximaAfterATime) {
  cosim::CmgMetricsOptions o;
  o.after_s = 0.15;
  const auto m =
      cosim::compute_cmg_metrics(state_table({{1e-3, 0}, {1e-4, 0}, {2e-4, 0}}), nullptr, o);
  EXPECT_FALSE(m.settle_time_s.has_value());
  EXPECT_DOUBLE_EQ(m.max_abs_theta_x, 2e-4);
}

TEST(CmgRunMetrics, EnergyIsEq25WithHeldCommands) {
  // J = sum (2 |H u1 u2| + |I x10 u3| + k) h with H = 1000, I = 13, x10 = 0.5, h = 0.1.
  const auto s = state_table({{0, 0}, {0, 0}});
  cosim::CsvTable c;
  c.header = {"step", "t", "u1", "u2", "u3"};
  c.rows = {{0, 0.0, 0.01, -0.02, 0.1}, {1, 0.1, 0.0, 0.0, 0.0}};
  cosim::CmgMetricsOptions o;
  o.k_time = 1.0;
  const auto m = cosim::compute_cmg_metrics(s, &c, o);
  ASSERT_TRUE(m.energy_eq25.has_value());
  const double expected =
      (2 * 1000 * 0.01 * 0.02 + 13 * 0.5 * 0.1 + 1.0) * 0.1 + (0 + 0 + 1.0) * 0.1;
  EXPECT_NEAR(*m.energy_eq25, expected, 1e-15);
  EXPECT_DOUBLE_EQ(m.peak_abs_u2, 0.02);
}

TEST(CmgRunMetrics, SaturationEventsCountRisingEdges) {
  cosim::CsvTable sat;
  sat.header = {"step", "t", "u1", "u2", "u3", "theta3_dot"};
  sat.rows = {{0, 0, 0, 0, 0, 0},
              {1, 1, 1, 0, 1, 0},
              {2, 2, 1, 0, 0, 0},
              {3, 3, 0, 0, 1, 0},
              {4, 4, 1, 0, 1, 0}};
  const auto m = cosim::compute_cmg_metrics(state_table({{0, 0}}), nullptr, {}, &sat);
  ASSERT_TRUE(m.saturation_events.has_value());
  EXPECT_EQ((*m.saturation_events)["u1"], 2);
  EXPECT_EQ((*m.saturation_events)["u3"], 2);
  EXPECT_EQ((*m.saturation_events)["u2"], 0);
  EXPECT_EQ((*m.saturation_events)["total"], 4);
}

TEST(CmgRunMetrics, LimitCyclePeriodCountsUpwardCrossingsWithHysteresis) {
  // A sine of period 2 s sampled every 0.1 s, with chatter around zero that must not count.
  std::vector<std::pair<double, double>> xy;
  for (int k = 0; k <= 100; ++k) {
    double x = 1e-4 * std::sin(M_PI * 0.1 * k + 0.3);
    if (k == 41) x = 1e-7;  // a blip through zero inside a half period
    xy.push_back({x, 3e-5});
  }
  cosim::CmgMetricsOptions o;
  o.after_s = 1.0;
  const auto m = cosim::compute_cmg_metrics(state_table(xy), nullptr, o);
  ASSERT_TRUE(m.limit_cycle_period_s.has_value());
  EXPECT_NEAR(*m.limit_cycle_period_s, 2.0, 1e-9);
  EXPECT_NEAR(m.limit_cycle_radius, std::hypot(1e-4, 3e-5), 1e-6);
  EXPECT_EQ(m.to_json()["limit_cycle_amplitude"], m.max_abs_theta_x);
  // No oscillation: no period.
  EXPECT_FALSE(
      cosim::compute_cmg_metrics(state_table({{1e-4, 0}, {5e-5, 0}, {1e-5, 0}}), nullptr, {})
          .limit_cycle_period_s.has_value());
}
