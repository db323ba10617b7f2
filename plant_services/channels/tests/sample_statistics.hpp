#pragma once
// Sample moments and the z-score tests the channel statistics tests use. Each test states its
// false-alarm rate: |z| <= 5 is exceeded by chance with probability 5.7e-7 for a normal
// statistic (the draws are seeded, so a given build passes or fails every time; the bound says
// how unlikely a correct implementation is to be caught out by its own seed).
#include <cmath>
#include <vector>

namespace cosim::test {

inline constexpr double kZ = 5.0;

struct Moments {
  double n = 0, mean = 0, var = 0, m4 = 0;
  // Standard errors of the mean and of the variance estimate.
  double se_mean() const { return std::sqrt(var / n); }
  double se_var() const { return std::sqrt((m4 - var * var) / n); }
};

inline Moments moments(const std::vector<double>& x) {
  Moments m;
  m.n = static_cast<double>(x.size());
  for (double v : x) m.mean += v;
  m.mean /= m.n;
  for (double v : x) {
    const double d = v - m.mean;
    m.var += d * d;
    m.m4 += d * d * d * d;
  }
  m.var /= m.n - 1;
  m.m4 /= m.n;
  return m;
}

inline double phi(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * M_PI); }
inline double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace cosim::test
