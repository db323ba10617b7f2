// MeasurementNoise: reproducible from (seed, participant), independent across either, and of
// the stated standard deviation.
#include "measurement_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace cosim {
namespace {

std::vector<double> draws(double std_dev, std::uint64_t seed, const std::string& name, int n) {
  MeasurementNoise noise(std_dev, seed, name);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(noise.sample());
  return out;
}

TEST(MeasurementNoise, SameSeedAndNameGiveTheSameSequence) {
  EXPECT_EQ(draws(1e-6, 7, "sensor", 1000), draws(1e-6, 7, "sensor", 1000));
}

TEST(MeasurementNoise, AnotherSeedOrAnotherParticipantGivesAnotherSequence) {
  EXPECT_NE(draws(1e-6, 7, "sensor", 10), draws(1e-6, 8, "sensor", 10));
  EXPECT_NE(draws(1e-6, 7, "sensor", 10), draws(1e-6, 7, "sensor_b", 10));
}

TEST(MeasurementNoise, HasTheStatedStandardDeviationAndZeroMean) {
  const auto d = draws(2.0, 1, "sensor", 200000);
  double mean = 0, sq = 0;
  for (double v : d) mean += v;
  mean /= static_cast<double>(d.size());
  for (double v : d) sq += (v - mean) * (v - mean);
  const double sd = std::sqrt(sq / static_cast<double>(d.size() - 1));
  // 200000 draws: the standard error of the mean is 2/sqrt(2e5) = 0.0045, of the sd ~0.0032.
  EXPECT_NEAR(mean, 0.0, 0.025);
  EXPECT_NEAR(sd, 2.0, 0.02);
}

TEST(MeasurementNoise, ZeroStandardDeviationIsNoNoise) {
  for (double v : draws(0.0, 1, "sensor", 100)) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace cosim
