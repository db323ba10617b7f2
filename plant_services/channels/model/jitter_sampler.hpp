#pragma once
// Draws a channel's random extra delay per sample (seconds) from the distribution its settings
// name (cosim/core/channel_settings.hpp): uniform(min, max); normal(mean, std) truncated at 0
// (the truncated distribution, by rejection: a draw below 0 is drawn again, so the moments are
// those of the truncated normal); offset + exponential(mean); or an empirical distribution (a
// measured delay picked with probability proportional to its count).
#include <random>

#include "cosim/core/channel_settings.hpp"

namespace cosim {

class JitterSampler {
 public:
  JitterSampler(JitterSpec spec, std::mt19937_64 rng);
  double draw();
  const JitterSpec& spec() const { return spec_; }

 private:
  JitterSpec spec_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_;
  std::normal_distribution<double> normal_;
  std::exponential_distribution<double> exponential_;
  std::discrete_distribution<std::size_t> pick_;
};

}  // namespace cosim
