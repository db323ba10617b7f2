#pragma once
// The CVODE settings the Table 2-1 reference tests integrate with: the plant's defaults with
// tolerances tight enough (rtol 1e-11) that integration error is far below the table's 4th
// decimal, so any mismatch is the model's, not the integrator's.
#include "tendon_plant_stepper.hpp"

namespace cosim {

inline CvodeSettings tendon_reference_cvode_settings() {
  CvodeSettings s = default_tendon_cvode_settings();
  s.rtol = 1e-11;
  s.atol = 1e-13;
  return s;
}

}  // namespace cosim
