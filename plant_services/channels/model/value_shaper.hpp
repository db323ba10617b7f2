#pragma once
// What a channel does to the values it carries, field by field, in the order a sensor's
// electronics would: bias, additive white Gaussian noise, quantization (to the nearest multiple
// of the LSB), saturation (clamped to [lo, hi]). Fields with none of these pass unchanged, bit
// for bit. Noise is drawn from the channel's noise stream (channel_rng.hpp), one draw per noisy
// field per sample, in field order.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "cosim/core/channel_settings.hpp"
#include "measurement_noise.hpp"

namespace cosim {

class ValueShaper {
 public:
  ValueShaper(const ChannelSettings& c, std::uint64_t run_seed, const std::string& channel_name)
      : bias_(c.bias),
        noise_std_(c.noise_std),
        lsb_(c.lsb),
        lo_(c.lo),
        hi_(c.hi),
        active_(c.shapes_values()),
        noise_(1.0, run_seed, channel_name) {}

  bool active() const { return active_; }

  void apply(std::vector<double>& v) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (bias_[i] != 0) v[i] += bias_[i];
      if (noise_std_[i] > 0) v[i] += noise_.sample(noise_std_[i]);
      if (lsb_[i] > 0) v[i] = lsb_[i] * std::nearbyint(v[i] / lsb_[i]);
      if (v[i] < lo_[i]) v[i] = lo_[i];
      if (v[i] > hi_[i]) v[i] = hi_[i];
    }
  }

 private:
  std::vector<double> bias_, noise_std_, lsb_, lo_, hi_;
  bool active_;
  MeasurementNoise noise_;
};

}  // namespace cosim
