#include "tendon_lqr_feedback.hpp"

#include <stdexcept>

#include "tendon_linearization.hpp"

namespace cosim {

bool TendonFeedbackOutput::any_saturated() const noexcept {
  for (TendonSaturation s : saturated)
    if (s != TendonSaturation::kNone) return true;
  return false;
}

TendonLqrFeedback::TendonLqrFeedback(TendonState x_f, TendonCommand u_f,
                                     Eigen::Matrix<double, 4, 6> G, double u_max)
    : x_f_(x_f), u_f_(u_f), G_(std::move(G)), u_max_(u_max) {
  if (!(u_max_ > 0.0)) throw std::invalid_argument("TendonLqrFeedback: u_max must be > 0");
}

TendonFeedbackOutput TendonLqrFeedback::operator()(const TendonState& x) const {
  const Eigen::Matrix<double, 6, 1> dx = to_vector(x) - to_vector(x_f_);
  const Eigen::Vector4d u = to_vector(u_f_) - G_ * dx;  // eq. (6.3)
  TendonFeedbackOutput out;
  out.u_unclamped = to_command(u);
  Eigen::Vector4d c = u;
  for (int i = 0; i < 4; ++i) {
    const auto si = static_cast<std::size_t>(i);
    if (u(i) < 0.0) {
      c(i) = 0.0;  // eq. (5.13): a tendon cannot push
      out.saturated[si] = TendonSaturation::kLow;
    } else if (u(i) > u_max_) {
      c(i) = u_max_;
      out.saturated[si] = TendonSaturation::kHigh;
    }
  }
  out.u = to_command(c);
  return out;
}

}  // namespace cosim
