#include "jitter_sampler.hpp"

#include <utility>

namespace cosim {

JitterSampler::JitterSampler(JitterSpec spec, std::mt19937_64 rng)
    : spec_(std::move(spec)), rng_(std::move(rng)) {
  switch (spec_.kind) {
    case JitterKind::uniform:
      uniform_ = std::uniform_real_distribution<double>(spec_.min, spec_.max);
      break;
    case JitterKind::normal:
      normal_ = std::normal_distribution<double>(spec_.mean, spec_.std);
      break;
    case JitterKind::exponential:
      exponential_ = std::exponential_distribution<double>(1.0 / spec_.mean);
      break;
    case JitterKind::empirical:
      if (spec_.weights.empty()) spec_.weights.assign(spec_.values.size(), 1.0);
      pick_ = std::discrete_distribution<std::size_t>(spec_.weights.begin(), spec_.weights.end());
      break;
    case JitterKind::none:
      break;
  }
}

double JitterSampler::draw() {
  switch (spec_.kind) {
    case JitterKind::none:
      return 0.0;
    case JitterKind::uniform:
      return spec_.min == spec_.max ? spec_.min : uniform_(rng_);
    case JitterKind::normal: {
      if (spec_.std == 0) return spec_.mean;
      for (;;) {  // mean >= 0, so at least half the draws are accepted
        const double v = normal_(rng_);
        if (v >= 0) return v;
      }
    }
    case JitterKind::exponential:
      return spec_.offset + exponential_(rng_);
    case JitterKind::empirical:
      return spec_.values[pick_(rng_)];
  }
  return 0.0;
}

}  // namespace cosim
