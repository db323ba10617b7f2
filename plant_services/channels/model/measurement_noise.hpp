#pragma once
// Additive white Gaussian measurement noise, reproducible: the generator is seeded from the
// run's seed and the participant's name (channel_rng.hpp), so the same scenario and seed give
// the same noise sequence on every host and vendor (the draws happen in step order, one per
// noisy field).
#include <cstdint>
#include <random>
#include <string>

#include "channel_rng.hpp"

namespace cosim {

class MeasurementNoise {
 public:
  MeasurementNoise(double std_dev, std::uint64_t run_seed, const std::string& participant)
      : std_dev_(std_dev), rng_(channel_stream(run_seed, participant)), normal_(0.0, 1.0) {}

  bool enabled() const { return std_dev_ > 0.0; }
  double sample() { return enabled() ? std_dev_ * normal_(rng_) : 0.0; }
  // A draw of standard deviation `std_dev` from the same stream (per-field noise levels).
  double sample(double std_dev) { return std_dev * normal_(rng_); }

 private:
  double std_dev_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
};

}  // namespace cosim
