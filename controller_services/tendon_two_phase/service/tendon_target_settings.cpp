#include "tendon_target_settings.hpp"

#include <numbers>

namespace cosim {

TendonJointSetpoint tendon_target_from(const Settings& t) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  if (t.has("alpha") || t.has("beta")) {
    if (t.has("theta") || t.has("phi"))
      t.fail("",
             "give the target as {alpha, beta, psi} (deg) or {theta, phi, psi} (rad), not both");
    return to_joint(TendonPolarSetpoint{t.get_double("alpha", 0.0) * kDeg,
                                        t.get_double("beta", 0.0) * kDeg,
                                        t.get_double("psi", 0.0) * kDeg});
  }
  return {t.get_double("theta", 0.0), t.get_double("phi", 0.0), t.get_double("psi", 0.0)};
}

}  // namespace cosim
