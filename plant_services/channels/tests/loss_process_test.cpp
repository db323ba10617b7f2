// LossProcess: Bernoulli's loss rate, and the Gilbert-Elliott chain's stationary loss rate and
// mean burst length, over 1e5 samples (z-tests at |z| <= 5, false-alarm rate 5.7e-7 each).
#include "loss_process.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "channel_rng.hpp"
#include "sample_statistics.hpp"

namespace cosim {
namespace {

constexpr int kSamples = 100000;

std::vector<bool> fates(const LossSpec& spec, std::uint64_t seed = 1) {
  LossProcess p(spec, channel_stream(seed, "sensor", "loss"));
  std::vector<bool> out;
  for (int i = 0; i < kSamples; ++i) out.push_back(p.lose());
  return out;
}

double rate(const std::vector<bool>& f) {
  double lost = 0;
  for (bool b : f) lost += b ? 1 : 0;
  return lost / static_cast<double>(f.size());
}

TEST(LossProcess, BernoulliLosesAFractionP) {
  LossSpec s;
  s.kind = LossKind::bernoulli;
  s.p = 0.2;
  const double se = std::sqrt(s.p * (1 - s.p) / kSamples);
  EXPECT_LE(std::abs(rate(fates(s)) - s.p), test::kZ * se);
  s.p = 0;
  EXPECT_EQ(rate(fates(s)), 0.0);
  s.p = 1;
  EXPECT_EQ(rate(fates(s)), 1.0);
}

TEST(LossProcess, GilbertElliottHasTheStationaryLossRateAndMeanBurstLength) {
  LossSpec s;
  s.kind = LossKind::gilbert_elliott;
  s.p_good_to_bad = 0.05;
  s.p_bad_to_good = 0.25;
  s.loss_good = 0.0;
  s.loss_bad = 1.0;
  const auto f = fates(s);
  const double pi_bad = s.p_good_to_bad / (s.p_good_to_bad + s.p_bad_to_good);  // 1/6
  // Successive states are correlated (second eigenvalue lambda = 1 - p_gb - p_bg = 0.7): the
  // variance of the mean of a two-state chain is inflated by (1 + lambda) / (1 - lambda).
  const double lambda = 1 - s.p_good_to_bad - s.p_bad_to_good;
  const double se = std::sqrt(pi_bad * (1 - pi_bad) / kSamples * (1 + lambda) / (1 - lambda));
  EXPECT_LE(std::abs(rate(f) - pi_bad), test::kZ * se);
  // Bursts of losses last geometric(p_bg) samples: mean 1 / p_bg = 4, sd sqrt(1 - p) / p.
  std::vector<double> bursts;
  int run = 0;
  for (bool lost : f) {
    if (lost) {
      ++run;
    } else if (run > 0) {
      bursts.push_back(run);
      run = 0;
    }
  }
  const auto m = test::moments(bursts);
  const double mean = 1 / s.p_bad_to_good;
  const double sd = std::sqrt(1 - s.p_bad_to_good) / s.p_bad_to_good;
  EXPECT_LE(std::abs(m.mean - mean), test::kZ * sd / std::sqrt(m.n)) << m.mean;
}

TEST(LossProcess, GilbertElliottLossesInsideTheStates) {
  LossSpec s;
  s.kind = LossKind::gilbert_elliott;
  s.p_good_to_bad = 0.1;
  s.p_bad_to_good = 0.3;
  s.loss_good = 0.01;
  s.loss_bad = 0.5;
  const double pi_bad = 0.25;
  const double expected = (1 - pi_bad) * s.loss_good + pi_bad * s.loss_bad;
  // Conservative: the variance of a loss indicator, inflated as for the chain above.
  const double lambda = 1 - s.p_good_to_bad - s.p_bad_to_good;
  const double se = std::sqrt(expected * (1 - expected) / kSamples * (1 + lambda) / (1 - lambda));
  EXPECT_LE(std::abs(rate(fates(s)) - expected), test::kZ * se);
}

}  // namespace
}  // namespace cosim
