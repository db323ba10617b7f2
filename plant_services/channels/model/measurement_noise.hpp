#pragma once
// Additive white Gaussian measurement noise, reproducible: the generator is seeded from the
// run's seed and the participant's name, so the same scenario and seed give the same noise
// sequence on every host and vendor (the draws happen in step order, one per noisy field).
// std::normal_distribution is implementation-defined across standard libraries, so
// "reproducible" means for one build, which is what comparing recordings needs.
#include <cstdint>
#include <random>
#include <string>

namespace cosim {

class MeasurementNoise {
 public:
  MeasurementNoise(double std_dev, std::uint64_t run_seed, const std::string& participant)
      : std_dev_(std_dev), rng_(seed_of(run_seed, participant)), normal_(0.0, 1.0) {}

  bool enabled() const { return std_dev_ > 0.0; }
  double sample() { return enabled() ? std_dev_ * normal_(rng_) : 0.0; }

 private:
  static std::seed_seq::result_type mix(std::uint64_t v, int shift) {
    return static_cast<std::seed_seq::result_type>(v >> shift);
  }
  static std::mt19937_64 seed_of(std::uint64_t run_seed, const std::string& participant) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the name
    for (unsigned char c : participant) h = (h ^ c) * 1099511628211ull;
    std::seed_seq seq{mix(run_seed, 0), mix(run_seed, 32), mix(h, 0), mix(h, 32)};
    return std::mt19937_64(seq);
  }

  double std_dev_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
};

}  // namespace cosim
