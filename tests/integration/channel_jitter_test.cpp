// Jittery, lossy channels through real processes (deploy/scenarios/cmg_jitter.yaml): the same
// scenario and seed give byte-identical recordings on every DDS vendor and on rerun, another seed
// another realisation; and the draws log (sensor.draws.csv) has the loss rate and the delay
// distribution the scenario asks for. Statistical checks: a z-test at |z| <= 5 (false-alarm rate
// 5.7e-7) for loss rates, Pearson's chi-square over 10 equiprobable bins at 33.72 (9 degrees of
// freedom, false-alarm rate 1e-4) for delays.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "cosim/core/csv_signal_file.hpp"
#include "run_helpers.hpp"

using namespace cosim::testing;

namespace {

const std::vector<std::string> kCsvs = {"plant.state.csv", "sensor.measurement.csv",
                                        "sensor.draws.csv", "controller.command.csv"};

std::string run_jitter(const std::string& name, std::vector<std::string> extra) {
  const std::string dir = scratch_dir(name);
  std::vector<std::string> args = {"run", scenario("cmg_jitter"), "--out", dir, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cosim(args);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

struct Draws {
  std::vector<double> jitter;
  double lost = 0, n = 0, superseded = 0;
};

Draws draws_of(const std::string& dir) {
  const auto t = cosim::read_csv_table(dir + "/sensor.draws.csv");
  const int j = t.require_column("jitter"), l = t.require_column("lost"),
            s = t.require_column("superseded");
  Draws d;
  for (const auto& row : t.rows) {
    d.jitter.push_back(row[static_cast<std::size_t>(j)]);
    d.lost += row[static_cast<std::size_t>(l)];
    d.superseded += row[static_cast<std::size_t>(s)];
    d.n += 1;
  }
  return d;
}

// Pearson's chi-square of the draws over 10 bins of equal probability under `cdf`.
double chi_square(const std::vector<double>& x, const std::function<double(double)>& cdf) {
  std::vector<double> count(10, 0.0);
  for (double v : x) {
    const int bin = std::min(9, static_cast<int>(std::floor(cdf(v) * 10)));
    count[static_cast<std::size_t>(std::max(0, bin))] += 1;
  }
  const double expected = static_cast<double>(x.size()) / 10;
  double chi2 = 0;
  for (double c : count) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

constexpr double kChi2Critical = 33.72;  // 9 degrees of freedom, upper tail 1e-4

}  // namespace

TEST(CmgJitter, ByteIdenticalOnRerunAndOnEveryVendorAndAnotherSeedGivesAnotherRun) {
  const std::string a = run_jitter("jit_cyclone", {"--dds", "cyclone"});
  const std::string again = run_jitter("jit_again", {"--dds", "cyclone"});
  const std::string fast = run_jitter("jit_fast", {"--dds", "fast"});
  const std::string mixed = run_jitter("jit_mixed", {"--dds", "mixed"});
  const std::string seed2 = run_jitter("jit_seed2", {"--set", "seed=2"});
  for (const auto& f : kCsvs) {
    const std::string ref = read_file(a + "/" + f);
    ASSERT_FALSE(ref.empty()) << f;
    EXPECT_EQ(ref, read_file(again + "/" + f)) << f << " differs on rerun";
    EXPECT_EQ(ref, read_file(fast + "/" + f)) << f << " differs under Fast DDS";
    EXPECT_EQ(ref, read_file(mixed + "/" + f)) << f << " differs with mixed vendors";
  }
  EXPECT_NE(read_file(a + "/sensor.draws.csv"), read_file(seed2 + "/sensor.draws.csv"));
  EXPECT_NE(read_file(a + "/plant.state.csv"), read_file(seed2 + "/plant.state.csv"));
  // The impairments act: samples are lost and superseded, and the law still settles.
  const Draws d = draws_of(a);
  EXPECT_GT(d.lost, 0);
  EXPECT_GT(d.superseded, 0);
  EXPECT_EQ(read_manifest(a)["status"], "completed");
}

TEST(CmgJitter, UniformJitterAndBernoulliLossHaveTheirDistributionsInTheDrawsLog) {
  const double p = 0.2, lo = 0.001, hi = 0.004;
  const std::string dir =
      run_jitter("jit_uniform", {"--set", "seed=3", "--set", "duration=30s", "--set",
                                 "sensor.jitter={distribution: uniform, min: 1ms, max: 4ms}",
                                 "--set", "sensor.loss={model: bernoulli, p: 0.2}"});
  const Draws d = draws_of(dir);
  ASSERT_EQ(d.n, 6000);
  const double z = (d.lost / d.n - p) / std::sqrt(p * (1 - p) / d.n);
  EXPECT_LE(std::abs(z), 5.0) << "loss rate " << d.lost / d.n;
  const double chi2 = chi_square(d.jitter, [&](double v) { return (v - lo) / (hi - lo); });
  std::printf("uniform jitter: chi2 = %.2f (critical %.2f); loss z = %.2f\n", chi2, kChi2Critical,
              z);
  EXPECT_LT(chi2, kChi2Critical);
}

TEST(CmgJitter, ExponentialJitterAndGilbertElliottLossHaveTheirDistributionsInTheDrawsLog) {
  // The shipped scenario over 30 s: offset 0.5 ms + exponential(mean 3 ms); Gilbert-Elliott
  // with p_gb = 0.02, p_bg = 0.3, losing every sample in the bad state only.
  const std::string dir = run_jitter("jit_exponential", {"--set", "duration=30s"});
  const Draws d = draws_of(dir);
  ASSERT_EQ(d.n, 6000);
  const double pgb = 0.02, pbg = 0.3, pi_bad = pgb / (pgb + pbg), lambda = 1 - pgb - pbg;
  const double se = std::sqrt(pi_bad * (1 - pi_bad) / d.n * (1 + lambda) / (1 - lambda));
  const double z = (d.lost / d.n - pi_bad) / se;
  EXPECT_LE(std::abs(z), 5.0) << "loss rate " << d.lost / d.n << " vs " << pi_bad;
  const double chi2 =
      chi_square(d.jitter, [](double v) { return 1 - std::exp(-(v - 0.0005) / 0.003); });
  std::printf("exponential jitter: chi2 = %.2f (critical %.2f); Gilbert-Elliott loss z = %.2f\n",
              chi2, kChi2Critical, z);
  EXPECT_LT(chi2, kChi2Critical);
}

TEST(CmgJitter, ADrawsLogReplaysTheRunExactly) {
  const std::string a = run_jitter("jit_recorded", {});
  const std::string b = run_jitter(
      "jit_replayed", {"--set", "sensor.delay=replay " + a + "/sensor.draws.csv", "--set",
                       "sensor.jitter=null", "--set", "sensor.loss=null", "--set", "seed=99"});
  for (const auto& f : kCsvs) EXPECT_EQ(read_file(a + "/" + f), read_file(b + "/" + f)) << f;
}
