// The disturbance cases of NASA CR-66904 section IV-D / Table I.
#include "disturbance_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using cosim::DisturbanceSchedule;

TEST(DisturbanceSchedule, TableIStepIs25FtLbAboutX) {
  const auto s = DisturbanceSchedule::preset("step25");
  EXPECT_EQ(s.at(0.0).m_x, 25.0);
  EXPECT_EQ(s.at(1.7).m_x, 25.0);
  EXPECT_EQ(s.at(1.7).m_y, 0.0);
}

TEST(DisturbanceSchedule, TableIRampIs5tFtLb) {
  const auto s = DisturbanceSchedule::preset("ramp5t");
  EXPECT_DOUBLE_EQ(s.at(2.0).m_x, 10.0);
}

TEST(DisturbanceSchedule, TableISinesHaveAmplitude10AndTheReportsFrequencies) {
  // 10 sin(pi t), 10 sin(4 pi t), 10 sin(10 pi t): 0.5, 2 and 5 cycles per second.
  const double pi = std::numbers::pi;
  EXPECT_NEAR(DisturbanceSchedule::preset("sin_pi").at(0.5).m_x, 10.0, 1e-12);
  EXPECT_NEAR(DisturbanceSchedule::preset("sin_4pi").at(0.125).m_x, 10.0, 1e-12);
  EXPECT_NEAR(DisturbanceSchedule::preset("sin_10pi").at(0.05).m_x, 10.0, 1e-12);
  EXPECT_NEAR(DisturbanceSchedule::preset("sin_10pi").at(0.1).m_x, 10 * std::sin(pi), 1e-12);
}

TEST(DisturbanceSchedule, StartDelaysAndAxisSelects) {
  DisturbanceSchedule s;
  s.kind = DisturbanceSchedule::Kind::step;
  s.axis = DisturbanceSchedule::Axis::z;
  s.magnitude = 3.0;
  s.start = 1.0;
  EXPECT_EQ(s.at(0.5).m_z, 0.0);
  EXPECT_EQ(s.at(1.0).m_z, 3.0);
  EXPECT_EQ(s.at(1.0).m_x, 0.0);
}

TEST(DisturbanceSchedule, UnknownPresetNamesTheKnownOnes) {
  try {
    DisturbanceSchedule::preset("stepp");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("step25"), std::string::npos);
  }
}
