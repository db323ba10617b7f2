#include "tendon_types.hpp"

namespace cosim {

std::string_view to_string(TendonWrapping w) noexcept {
  switch (w) {
    case TendonWrapping::kBothWrapped:
      return "both pairs wrapped";
    case TendonWrapping::kPair12Unwrapped:
      return "pair 1-2 unwrapped";
    case TendonWrapping::kPair34Unwrapped:
      return "pair 3-4 unwrapped";
    case TendonWrapping::kBothUnwrapped:
      return "both pairs unwrapped";
    case TendonWrapping::kNotModelled:
      return "wrapping not modelled (rho = 0)";
  }
  return "unknown";
}

TendonParameters voltage_input_parameters(const TendonParameters& p) {
  TendonParameters v = p;
  v.Bm = p.Bm + p.K * p.K / p.R;  // eq. (F.4)
  v.K = p.K / p.R;                // eq. (F.4)
  return v;
}

}  // namespace cosim
