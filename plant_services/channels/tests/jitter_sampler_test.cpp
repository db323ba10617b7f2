// JitterSampler: each distribution's first two moments over 1e5 draws against the analytic
// ones (z-tests at |z| <= 5, false-alarm rate 5.7e-7 each; sample_statistics.hpp), and
// reproducibility from the channel's stream.
#include "jitter_sampler.hpp"

#include <gtest/gtest.h>

#include "channel_rng.hpp"
#include "sample_statistics.hpp"

namespace cosim {
namespace {

constexpr int kDraws = 100000;

std::vector<double> draws(const JitterSpec& spec, std::uint64_t seed = 1) {
  JitterSampler s(spec, channel_stream(seed, "sensor", "jitter"));
  std::vector<double> out;
  for (int i = 0; i < kDraws; ++i) out.push_back(s.draw());
  return out;
}

void expect_moments(const std::vector<double>& x, double mean, double var) {
  const auto m = test::moments(x);
  EXPECT_LE(std::abs(m.mean - mean), test::kZ * m.se_mean()) << "mean " << m.mean << " vs " << mean;
  EXPECT_LE(std::abs(m.var - var), test::kZ * m.se_var()) << "variance " << m.var << " vs " << var;
}

TEST(JitterSampler, UniformHasTheMomentsOfUniform) {
  JitterSpec s;
  s.kind = JitterKind::uniform;
  s.min = 0.002;
  s.max = 0.010;
  const auto x = draws(s);
  expect_moments(x, 0.006, 0.008 * 0.008 / 12);
  for (double v : x) ASSERT_TRUE(v >= s.min && v <= s.max);
}

TEST(JitterSampler, NormalIsTruncatedAtZeroWithTheTruncatedMoments) {
  JitterSpec s;
  s.kind = JitterKind::normal;
  s.mean = 0.001;
  s.std = 0.002;  // half a sigma above 0: about 31 % of the raw draws are rejected
  const auto x = draws(s);
  for (double v : x) ASSERT_GE(v, 0.0);
  // Normal truncated to [0, inf): alpha = -mean/std, lambda = phi(alpha) / (1 - Phi(alpha)),
  // mean' = mean + std lambda, var' = std^2 (1 + alpha lambda - lambda^2).
  const double alpha = -s.mean / s.std;
  const double lambda = test::phi(alpha) / (1 - test::Phi(alpha));
  expect_moments(x, s.mean + s.std * lambda,
                 s.std * s.std * (1 + alpha * lambda - lambda * lambda));
}

TEST(JitterSampler, ExponentialHasItsMeanPlusTheOffset) {
  JitterSpec s;
  s.kind = JitterKind::exponential;
  s.mean = 0.004;
  s.offset = 0.001;
  const auto x = draws(s);
  expect_moments(x, 0.005, 0.004 * 0.004);
  for (double v : x) ASSERT_GE(v, s.offset);
}

TEST(JitterSampler, EmpiricalDrawsTheValuesInProportionToTheirCounts) {
  JitterSpec s;
  s.kind = JitterKind::empirical;
  s.values = {0.001, 0.002, 0.010};
  s.weights = {1, 2, 1};
  const double mean = (0.001 + 2 * 0.002 + 0.010) / 4;
  const double ex2 = (0.001 * 0.001 + 2 * 0.002 * 0.002 + 0.010 * 0.010) / 4;
  const auto x = draws(s);
  expect_moments(x, mean, ex2 - mean * mean);
  for (double v : x) ASSERT_TRUE(v == 0.001 || v == 0.002 || v == 0.010);
}

TEST(JitterSampler, SameStreamSameDrawsAnotherSeedOthers) {
  JitterSpec s;
  s.kind = JitterKind::exponential;
  s.mean = 0.004;
  EXPECT_EQ(draws(s, 3), draws(s, 3));
  EXPECT_NE(draws(s, 3), draws(s, 4));
}

}  // namespace
}  // namespace cosim
