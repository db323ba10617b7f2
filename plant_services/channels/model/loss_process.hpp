#pragma once
// Which samples a channel loses: independently with probability p (Bernoulli), or by the
// two-state Gilbert-Elliott chain (good/bad states, losing with probability loss_good or
// loss_bad in each, moving good -> bad with p_good_to_bad and bad -> good with p_bad_to_good
// after every sample). The chain starts in a state drawn from its stationary distribution
// (pi_bad = p_gb / (p_gb + p_bg)), so a short run has the long-run loss rate
//   pi_good * loss_good + pi_bad * loss_bad
// from its first sample; with loss_bad = 1, loss_good = 0 a burst lasts 1 / p_bg samples on
// average.
#include <random>

#include "cosim/core/channel_settings.hpp"

namespace cosim {

class LossProcess {
 public:
  LossProcess(LossSpec spec, std::mt19937_64 rng);
  bool lose();  // the fate of the next sample
  bool in_bad_state() const { return bad_; }

 private:
  LossSpec spec_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> u_{0.0, 1.0};
  bool bad_ = false;
};

}  // namespace cosim
