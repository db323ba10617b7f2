#pragma once
// A plant's `cvode:` settings block (rtol, atol, max_steps) over the plant's own defaults, the
// same for every CVODE plant (cmg_plant, tendon_plant). Apart from cvode_integrator.hpp so that
// the integrator itself needs no scenario code.
#include "cosim/core/settings.hpp"
#include "cvode_integrator.hpp"

namespace cosim {

// `defaults` with what plant settings `s` give under `cvode`; a tolerance that is not > 0 is
// refused at its key.
CvodeSettings cvode_settings_from(const Settings& s, CvodeSettings defaults);

}  // namespace cosim
