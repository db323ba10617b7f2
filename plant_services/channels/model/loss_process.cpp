#include "loss_process.hpp"

#include <utility>

namespace cosim {

LossProcess::LossProcess(LossSpec spec, std::mt19937_64 rng)
    : spec_(std::move(spec)), rng_(std::move(rng)) {
  if (spec_.kind == LossKind::gilbert_elliott) {
    const double pi_bad = spec_.p_good_to_bad / (spec_.p_good_to_bad + spec_.p_bad_to_good);
    bad_ = u_(rng_) < pi_bad;
  }
}

bool LossProcess::lose() {
  switch (spec_.kind) {
    case LossKind::none:
      return false;
    case LossKind::bernoulli:
      return u_(rng_) < spec_.p;
    case LossKind::gilbert_elliott: {
      const bool lost = u_(rng_) < (bad_ ? spec_.loss_bad : spec_.loss_good);
      const double move = u_(rng_);
      bad_ = bad_ ? !(move < spec_.p_bad_to_good) : move < spec_.p_good_to_bad;
      return lost;
    }
  }
  return false;
}

}  // namespace cosim
