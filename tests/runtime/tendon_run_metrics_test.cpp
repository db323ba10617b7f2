// The tendon move metrics (orchestrator/src/tendon_run_metrics.cpp) on small hand-made tables:
// enter-and-stay within the radius of the target, final error, peak currents, and saturation
// time counted only under feedback (after the switch to phase 2).
#include "cosim/orchestrator/tendon_run_metrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "cosim/orchestrator/run_metrics.hpp"

namespace {

// Rows of (theta, phi, psi) every 0.1 s.
cosim::CsvTable state_table(const std::vector<std::array<double, 3>>& q) {
  cosim::CsvTable t;
  t.header = {"step", "t", "theta", "phi", "psi", "theta_dot", "phi_dot", "psi_dot"};
  for (std::size_t k = 0; k < q.size(); ++k)
    t.rows.push_back({double(k), 0.1 * double(k), q[k][0], q[k][1], q[k][2], 0, 0, 0});
  return t;
}

cosim::CsvTable command_table(const std::vector<std::array<double, 4>>& u) {
  cosim::CsvTable t;
  t.header = {"step", "t", "I1", "I2", "I3", "I4"};
  for (std::size_t k = 0; k < u.size(); ++k)
    t.rows.push_back({double(k), 0.1 * double(k), u[k][0], u[k][1], u[k][2], u[k][3]});
  return t;
}

const cosim::TendonJointSetpoint kTarget{0.4, 0.3, 0.0};

TEST(TendonRunMetrics, SettleIsEnterAndStayOnTheNormOfTheThreeAngleErrors) {
  // Outside, inside, outside (0.008 rad off in each angle: 0.0139 rad, though each alone is
  // within 0.01), then inside for good from row 3 (t = 0.3).
  const auto s = state_table({{0, 0, 0},
                              {0.405, 0.3, 0.0},
                              {0.408, 0.308, 0.008},
                              {0.401, 0.299, 0.001},
                              {0.4, 0.3, 0.0005}});
  const auto m = cosim::compute_tendon_metrics(s, nullptr, kTarget, {});
  ASSERT_TRUE(m.settle_time_s.has_value());
  EXPECT_DOUBLE_EQ(*m.settle_time_s, 0.30000000000000004);
  EXPECT_DOUBLE_EQ(m.final_error_psi, 0.0005);
  EXPECT_NEAR(m.final_error, 0.0005, 1e-15);
  EXPECT_FALSE(m.saturation_time_s.has_value());  // no command table
  // Never inside at the end: null.
  const auto far = state_table({{0, 0, 0}, {0.4, 0.3, 0.0}, {0.5, 0.3, 0.0}});
  EXPECT_FALSE(cosim::compute_tendon_metrics(far, nullptr, kTarget, {}).settle_time_s);
  // A tighter radius moves the settle time later.
  cosim::TendonMetricsOptions tight;
  tight.settle_radius = 0.0012;
  EXPECT_DOUBLE_EQ(*cosim::compute_tendon_metrics(s, nullptr, kTarget, tight).settle_time_s, 0.4);
}

TEST(TendonRunMetrics, PeaksAndSaturationUnderFeedbackOnly) {
  const auto s = state_table({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}});
  // Rows 0-1: phase 1 on its bounds (bang-bang); row 2: interior; row 3: I4 clamped at u_max;
  // row 4: I2 clamped at 0.
  const auto c = command_table(
      {{4.4, 0, 4.4, 0}, {4.4, 0, 0, 4.4}, {2, 1, 3, 1}, {2, 1, 3, 4.4}, {2, 0, 3, 1}});
  cosim::TendonMetricsOptions o;
  o.switch_time_s = 0.2;
  const auto m = cosim::compute_tendon_metrics(s, &c, kTarget, o);
  EXPECT_DOUBLE_EQ(m.peak_current[0], 4.4);
  EXPECT_DOUBLE_EQ(m.peak_current[1], 1.0);
  EXPECT_DOUBLE_EQ(m.peak_current[2], 4.4);
  EXPECT_DOUBLE_EQ(m.peak_current[3], 4.4);
  ASSERT_TRUE(m.saturation_time_s.has_value());
  EXPECT_NEAR(*m.saturation_time_s, 0.2, 1e-12);  // rows 3 and 4, 0.1 s each
  // Without a switch (a plain regulator) every row counts: 4 of 5.
  const auto all = cosim::compute_tendon_metrics(s, &c, kTarget, {});
  EXPECT_NEAR(*all.saturation_time_s, 0.4, 1e-12);
  const auto j = m.to_json();
  EXPECT_EQ(j["peak_current_I4"], 4.4);
  EXPECT_TRUE(j["settle_time_s"].is_null());  // the arm never came near the target
}

// Several moves (tendon_targets.yaml): each target is measured on its own rows, from the step
// it was recorded at to the next one's, its settle time counted from its own time; a
// standby's shadow rows of the target signal are not targets.
TEST(TendonRunMetrics, SeveralTargetsAreMeasuredEachOnItsOwnRows) {
  const cosim::TendonJointSetpoint second{0.1, -0.2, 0.0};
  const auto s = state_table({{0, 0, 0},
                              {0.3, 0.2, 0.0},
                              {0.4, 0.3, 0.0},  // target 1 reached at t = 0.2
                              {0.4, 0.3, 0.0},  // target 2 from t = 0.3, never reached
                              {0.3, 0.0, 0.0},
                              {0.2, -0.1, 0.0}});
  cosim::CsvTable targets;
  targets.header = {"step", "t", "target_id", "theta", "phi", "psi", "shadow"};
  targets.rows = {{0, 0.0, 1, kTarget.theta, kTarget.phi, 0, 0},
                  {0, 0.0, 1, kTarget.theta, kTarget.phi, 0, 1},  // a standby's copy
                  {3, 0.3, 2, second.theta, second.phi, 0, 0}};
  const auto m = cosim::compute_tendon_target_metrics(s, nullptr, targets, {}, {});
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].target_id, 1);
  ASSERT_TRUE(m[0].settle_after_s.has_value());
  EXPECT_DOUBLE_EQ(*m[0].settle_after_s, 0.2);
  EXPECT_DOUBLE_EQ(m[0].end_s, 0.2);  // its last row, before target 2's step
  EXPECT_EQ(m[0].metrics.final_error, 0.0);
  EXPECT_EQ(m[1].target_id, 2);
  EXPECT_DOUBLE_EQ(m[1].at_s, 0.3);
  EXPECT_FALSE(m[1].settle_after_s.has_value());
  EXPECT_NEAR(m[1].metrics.final_error, std::hypot(0.1, 0.1), 1e-15);
  cosim::TendonMetricsOptions o;
  o.steps_planned = 6;
  const auto j = cosim::tendon_targets_to_json(m, 6, o);
  EXPECT_TRUE(j["settle_time_s"].is_null());  // target 2 never settled
  EXPECT_EQ(j["target_1_settle_time_s"], 0.2);
  EXPECT_TRUE(j["target_2_settle_time_s"].is_null());
  EXPECT_EQ(j["target_theta"], second.theta);
  EXPECT_EQ(j["targets"].size(), 2u);
  EXPECT_FALSE(j["diverged"]);
  EXPECT_TRUE(cosim::tendon_targets_to_json(m, 5, o)["diverged"]);  // stopped a step early
  // Every number of these metrics is a column the provider declares (run_metrics.cpp), what a
  // sweep checks --plot and --until against before any run.
  const auto& declared = cosim::run_metrics_providers()[0].numbers;
  for (const auto& [name, v] : j.items()) {
    if (!v.is_number() && !v.is_boolean() && !v.is_null()) continue;
    std::string pattern = name;
    if (pattern.rfind("target_", 0) == 0 && std::isdigit(static_cast<unsigned char>(pattern[7])))
      pattern = "target_N_" + pattern.substr(pattern.find('_', 7) + 1);
    EXPECT_NE(std::find(declared.begin(), declared.end(), pattern), declared.end()) << name;
  }
}

}  // namespace
